// SPDX-License-Identifier: Apache-2.0
#include "compiler/text_scan.h"

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace biimaps {

bool IsAscii(std::string_view text) {
  uint64_t acc = 0;
  size_t i = 0;
  for (; i + 8 <= text.size(); i += 8) {
    uint64_t word = 0;
    std::memcpy(&word, text.data() + i, sizeof word);
    acc |= word;
  }
  for (; i < text.size(); ++i) acc |= static_cast<unsigned char>(text[i]);
  return (acc & 0x8080808080808080ULL) == 0;
}

}  // namespace biimaps
