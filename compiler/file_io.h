// SPDX-License-Identifier: Apache-2.0
// Reading whole files: what the front end, the binary reader and the CLI
// read plans, binaries and scripts with. A failure to read is the
// environment's problem, not the input's, and is kept apart from
// diagnostics.
#ifndef BIIMAPS_COMPILER_FILE_IO_H_
#define BIIMAPS_COMPILER_FILE_IO_H_

#include <cstdint>
#include <string>

#include "compiler/byte_hash.h"
#include "compiler/status.h"

namespace biimaps {

// Reads a whole file into `out`, refusing more than max_bytes (too_large
// set, `out` empty, nothing read past the limit; a regular file is refused
// before its first byte is read: that is not a failure, the status is ok).
// Returns kIoError ("cannot open 'x.xml': No such file or directory") when
// the file cannot be read. `hash`, if set, is fed every byte that ends up
// in `out`, in order, as it is read (in pieces of 1 MiB or less, while
// they are in the cache); when too_large is set, what it was fed means
// nothing.
Status ReadFileBytes(const std::string& path, uint64_t max_bytes,
                     std::string& out, bool& too_large,
                     ByteHasher* hash = nullptr);

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_FILE_IO_H_
