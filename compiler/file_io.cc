// SPDX-License-Identifier: Apache-2.0
#include "compiler/file_io.h"

#include <fmt/format.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "compiler/memory_hint.h"

namespace biimaps {

namespace {

constexpr size_t kPiece = size_t{1} << 20;

}  // namespace

Status ReadFileBytes(const std::string& path, uint64_t max_bytes,
                     std::string& out, bool& too_large, ByteHasher* hash) {
  too_large = false;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return IoFailure(
        fmt::format("cannot open '{}': {}", path, std::strerror(errno)));
  }
  struct stat st {};
  uint64_t expected = 0;
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      return IoFailure(fmt::format("cannot read '{}': Is a directory", path));
    }
    // Refuse before reading a byte: a huge file costs nothing.
    if (S_ISREG(st.st_mode) && static_cast<uint64_t>(st.st_size) > max_bytes) {
      too_large = true;
      out.clear();
      return {};
    }
    if (S_ISREG(st.st_mode)) expected = static_cast<uint64_t>(st.st_size);
  }
  out.clear();
  // A regular file into a buffer of its size: no copies as the buffer
  // grows (plans may be hundreds of megabytes). Read a piece at a time, so
  // that `hash` reads each piece while it is still in the cache.
  if (expected > 0) {
    out.reserve(expected);
    AdviseHugePages(out.data(), expected);
    out.resize(expected);
    size_t got = 0;
    while (got < expected) {
      const size_t want =
          std::min<size_t>(kPiece, static_cast<size_t>(expected) - got);
      in.read(out.data() + got, static_cast<std::streamsize>(want));
      const auto read = static_cast<size_t>(in.gcount());
      if (hash != nullptr) hash->Update(out.data() + got, read);
      got += read;
      if (read < want) break;
    }
    out.resize(got);
    if (in.bad())
      return IoFailure(
          fmt::format("cannot read '{}': {}", path, std::strerror(errno)));
    if (got < expected) return {};  // it shrank: what was there
  }
  // Pipes and other unsized files, or a file that grew since stat: read
  // in chunks up to the limit.
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    const auto read = static_cast<size_t>(in.gcount());
    out.append(chunk, read);
    if (out.size() > max_bytes) {
      too_large = true;
      out.clear();
      return {};
    }
    if (hash != nullptr) hash->Update(chunk, read);
  }
  if (in.bad())
    return IoFailure(
        fmt::format("cannot read '{}': {}", path, std::strerror(errno)));
  return {};
}

}  // namespace biimaps
