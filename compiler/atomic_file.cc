// SPDX-License-Identifier: Apache-2.0
#include "compiler/atomic_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace biimaps {
namespace {

Status ErrnoError(std::string_view what, const std::string& path, int err) {
  return IoFailure(
      fmt::format("cannot {} '{}': {}", what, path, std::strerror(err)));
}

// Writes all of `bytes` to fd, retrying short writes and EINTR.
int WriteAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    bytes.remove_prefix(static_cast<size_t>(n));
  }
  return 0;
}

}  // namespace

namespace {

// Writes to a file that is not a regular file (a device such as
// /dev/null, a FIFO, a terminal) where it is: renaming over it would
// replace the device node itself (as root) with a regular file.
Status WriteThrough(const std::string& path, std::string_view bytes) {
  int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return ErrnoError("write", path, errno);
  int err = WriteAll(fd, bytes);
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) return ErrnoError("write", path, err);
  return {};
}

// Where the bytes must end up: `path`, or the final target of a
// symbolic link at `path`, so that the link stays a link.
std::string Target(const std::string& path) {
  struct stat link {};
  if (::lstat(path.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) return path;
  char* resolved = ::realpath(path.c_str(), nullptr);
  if (resolved == nullptr) return path;  // dangling: replaced, as before
  std::string target(resolved);
  std::free(resolved);
  return target;
}

Status WriteWithMode(const std::string& path, std::string_view bytes,
                     mode_t mode) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) &&
      !S_ISDIR(st.st_mode)) {
    return WriteThrough(path, bytes);
  }
  const std::string target = Target(path);
  std::string temp = target + ".tmp-XXXXXX";
  int fd = ::mkstemp(temp.data());
  if (fd < 0) return ErrnoError("write", path, errno);
  int err = WriteAll(fd, bytes);
  if (err == 0 && ::fsync(fd) != 0) err = errno;
  // mkstemp creates 0600, so a secret is never readable by others, not
  // even for a moment; ordinary outputs are then opened up to 0644.
  if (err == 0 && mode != 0600 && ::fchmod(fd, mode) != 0) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err == 0 && std::rename(temp.c_str(), target.c_str()) != 0) err = errno;
  if (err != 0) {
    ::unlink(temp.c_str());
    return ErrnoError("write", path, err);
  }
  return {};
}

}  // namespace

Status WriteFileAtomically(const std::string& path, std::string_view bytes) {
  return WriteWithMode(path, bytes, 0644);
}

Status WriteSecretFileAtomically(const std::string& path,
                                 std::string_view bytes) {
  return WriteWithMode(path, bytes, 0600);
}

}  // namespace biimaps
