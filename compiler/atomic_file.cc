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
#include <utility>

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

}  // namespace

AtomicFileWriter::AtomicFileWriter(std::string path, std::string target,
                                   std::string temp, int fd, mode_t mode)
    : path_(std::move(path)),
      target_(std::move(target)),
      temp_(std::move(temp)),
      fd_(fd),
      mode_(mode) {}

AtomicFileWriter::AtomicFileWriter(AtomicFileWriter&& other) noexcept
    : path_(std::move(other.path_)),
      target_(std::move(other.target_)),
      temp_(std::move(other.temp_)),
      fd_(std::exchange(other.fd_, -1)),
      mode_(other.mode_),
      error_(other.error_) {}

AtomicFileWriter& AtomicFileWriter::operator=(
    AtomicFileWriter&& other) noexcept {
  if (this != &other) {
    Discard();
    path_ = std::move(other.path_);
    target_ = std::move(other.target_);
    temp_ = std::move(other.temp_);
    fd_ = std::exchange(other.fd_, -1);
    mode_ = other.mode_;
    error_ = other.error_;
  }
  return *this;
}

AtomicFileWriter::~AtomicFileWriter() { Discard(); }

void AtomicFileWriter::Discard() {
  if (fd_ < 0) return;
  ::close(fd_);
  fd_ = -1;
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

StatusOr<AtomicFileWriter> AtomicFileWriter::Open(const std::string& path,
                                                  mode_t mode) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) &&
      !S_ISDIR(st.st_mode)) {
    // A device, a FIFO, a terminal: written where it is (atomic_file.h).
    int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) return ErrnoError("write", path, errno);
    return AtomicFileWriter(path, path, std::string(), fd, mode);
  }
  std::string target = Target(path);
  std::string temp = target + ".tmp-XXXXXX";
  int fd = ::mkstemp(temp.data());
  if (fd < 0) return ErrnoError("write", path, errno);
  return AtomicFileWriter(path, std::move(target), std::move(temp), fd, mode);
}

void AtomicFileWriter::Append(std::string_view bytes) {
  if (fd_ < 0 || error_ != 0) return;
  error_ = WriteAll(fd_, bytes);
}

Status AtomicFileWriter::Commit() {
  if (fd_ < 0) return ErrnoError("write", path_, EBADF);
  int err = error_;
  const bool through = temp_.empty();
  if (err == 0 && !through && ::fsync(fd_) != 0) err = errno;
  // mkstemp creates 0600, so a secret is never readable by others, not
  // even for a moment; ordinary outputs are then opened up to 0644.
  if (err == 0 && !through && mode_ != 0600 && ::fchmod(fd_, mode_) != 0)
    err = errno;
  if (::close(fd_) != 0 && err == 0) err = errno;
  fd_ = -1;
  if (err == 0 && !through && std::rename(temp_.c_str(), target_.c_str()) != 0)
    err = errno;
  if (err != 0) {
    if (!through) ::unlink(temp_.c_str());
    return ErrnoError("write", path_, err);
  }
  return {};
}

namespace {

Status WriteWithMode(const std::string& path, std::string_view bytes,
                     mode_t mode) {
  StatusOr<AtomicFileWriter> file = AtomicFileWriter::Open(path, mode);
  if (!file.ok()) return file.status();
  file->Append(bytes);
  return file->Commit();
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
