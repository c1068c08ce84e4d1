// SPDX-License-Identifier: Apache-2.0
// Writing output files so that a failure never leaves a half-written file:
// the bytes go to a temporary file beside the target, which is flushed and
// then renamed over it. An earlier file at the path stays intact on error.
#ifndef BIIMAPS_COMPILER_ATOMIC_FILE_H_
#define BIIMAPS_COMPILER_ATOMIC_FILE_H_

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

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_ATOMIC_FILE_H_
