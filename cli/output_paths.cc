// SPDX-License-Identifier: Apache-2.0
#include "cli/output_paths.h"

#include <fmt/format.h>
#include <sys/stat.h>

namespace biimaps::cli {

std::optional<std::string> OutputPathProblem(
    const std::string& option, const std::string& output,
    std::span<const std::string> inputs) {
  if (output.empty()) {
    return fmt::format("{}: the output path is empty", option);
  }
  struct stat out {};
  // An output that does not exist yet is no input's file.
  if (::stat(output.c_str(), &out) != 0) return std::nullopt;
  for (const std::string& input : inputs) {
    struct stat in {};
    if (::stat(input.c_str(), &in) != 0) continue;
    // Special files (a terminal, /dev/null) may be read and written.
    if (!S_ISREG(in.st_mode)) continue;
    if (in.st_dev == out.st_dev && in.st_ino == out.st_ino) {
      return fmt::format(
          "{} '{}' is the input '{}': refusing to overwrite an input", option,
          output, input);
    }
  }
  return std::nullopt;
}

}  // namespace biimaps::cli
