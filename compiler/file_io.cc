// SPDX-License-Identifier: Apache-2.0
#include "compiler/file_io.h"

#include <fmt/format.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "compiler/memory_hint.h"

namespace biimaps {

Status ReadFileBytes(const std::string& path, uint64_t max_bytes,
                     std::string& out, bool& too_large) {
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
  // A regular file in one read, into a buffer of its size: no copies as
  // the buffer grows (plans may be hundreds of megabytes).
  if (expected > 0) {
    out.reserve(expected);
    AdviseHugePages(out.data(), expected);
    out.resize(expected);
    in.read(out.data(), static_cast<std::streamsize>(expected));
    out.resize(static_cast<size_t>(in.gcount()));
    if (in.bad())
      return IoFailure(
          fmt::format("cannot read '{}': {}", path, std::strerror(errno)));
    if (out.size() < expected) return {};  // it shrank: what was there
  }
  // Pipes and other unsized files, or a file that grew since stat: read
  // in chunks up to the limit.
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    out.append(chunk, static_cast<size_t>(in.gcount()));
    if (out.size() > max_bytes) {
      too_large = true;
      out.clear();
      return {};
    }
  }
  if (in.bad())
    return IoFailure(
        fmt::format("cannot read '{}': {}", path, std::strerror(errno)));
  return {};
}

}  // namespace biimaps
