// SPDX-License-Identifier: Apache-2.0
// Writing output files so that a failure never leaves a half-written file:
// the bytes go to a temporary file beside the target, which is flushed and
// then renamed over it. An earlier file at the path stays intact on error.
#ifndef BIIMAPS_COMPILER_ATOMIC_FILE_H_
#define BIIMAPS_COMPILER_ATOMIC_FILE_H_

#include <sys/types.h>

#include <string>
#include <string_view>

#include "compiler/status.h"

namespace biimaps {

// Writes `bytes` to `path` atomically. Returns the failure, kIoError
// ("cannot write 'out.bpl': No space left on device").
//
// A regular file (or none) is replaced by rename; a symbolic link stays a
// link and its target is replaced. A path that names something else
// that can be opened for writing (a character or block device, a FIFO,
// also through a link: /dev/null, /dev/stdout on a terminal or pipe) is
// written through, in place: there is no earlier file to keep, and a
// rename would put a regular file where the device node was.
Status WriteFileAtomically(const std::string& path, std::string_view bytes);

// WriteFileAtomically for a secret (a signing key): the file is mode 0600
// from its creation on (mkstemp's mode, never widened), so no other user
// can read it at any moment. Special files are written through as above.
Status WriteSecretFileAtomically(const std::string& path,
                                 std::string_view bytes);

// WriteFileAtomically in pieces, for output too large to hold whole
// (`decompile` of a large plan): Open, Append each piece in order, then
// Commit. The file at the path changes only at a successful Commit, to
// exactly the bytes appended, as WriteFileAtomically would leave it; a
// writer destroyed without one removes its temporary file and leaves an
// earlier file intact. Special files are written through as above (each
// Append reaches the device at once). Move-only.
class AtomicFileWriter {
 public:
  // The temporary file beside `path`, or `path` itself when it is a
  // special file. Fails as WriteFileAtomically does. The file is created
  // 0600 and gets `mode` at Commit (0600: a secret, never widened).
  static StatusOr<AtomicFileWriter> Open(const std::string& path,
                                         mode_t mode = 0644);

  AtomicFileWriter(AtomicFileWriter&& other) noexcept;
  AtomicFileWriter& operator=(AtomicFileWriter&& other) noexcept;
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter();

  // Writes `bytes` after those appended before. After a failure later
  // calls do nothing: Commit reports the first failure.
  void Append(std::string_view bytes);
  // Flushes the file to disk and puts it in place. REQUIRES: called at
  // most once; the writer is done after it, whatever it returns.
  Status Commit();

 private:
  AtomicFileWriter(std::string path, std::string target, std::string temp,
                   int fd, mode_t mode);
  void Discard();

  std::string path_;    // as given, for messages
  std::string target_;  // what is replaced: path_, or a link's target
  std::string temp_;    // empty when writing through to a special file
  int fd_ = -1;
  mode_t mode_ = 0644;
  int error_ = 0;  // errno of the first failed write
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_ATOMIC_FILE_H_
