#include "compiler/atomic_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace biimaps {
namespace {

IoError ErrnoError(std::string_view what, const std::string& path, int err) {
  return IoError{
      fmt::format("cannot {} '{}': {}", what, path, std::strerror(err))};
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

std::optional<IoError> WriteFileAtomically(const std::string& path,
                                           std::string_view bytes) {
  std::string temp = path + ".tmp-XXXXXX";
  int fd = ::mkstemp(temp.data());
  if (fd < 0) return ErrnoError("write", path, errno);
  int err = WriteAll(fd, bytes);
  if (err == 0 && ::fsync(fd) != 0) err = errno;
  // mkstemp creates 0600; outputs are ordinary files.
  if (err == 0 && ::fchmod(fd, 0644) != 0) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err == 0 && std::rename(temp.c_str(), path.c_str()) != 0) err = errno;
  if (err != 0) {
    ::unlink(temp.c_str());
    return ErrnoError("write", path, err);
  }
  return std::nullopt;
}

}  // namespace biimaps
