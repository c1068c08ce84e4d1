// SPDX-License-Identifier: Apache-2.0
// Scans of text bytes a machine word at a time, shared by the maps from
// byte offsets to line and column (compiler/source_loc.h,
// compiler/position_map.h). In a header of its own so that a change to
// them does not touch every file that includes a SourceLoc.
#ifndef BIIMAPS_COMPILER_TEXT_SCAN_H_
#define BIIMAPS_COMPILER_TEXT_SCAN_H_

#include <string_view>

namespace biimaps {

// Whether every byte of `text` is ASCII, eight bytes at a time (the
// language server maps a multi-megabyte text on every edit, and the
// position map checks each line of a big plan).
[[nodiscard]] bool IsAscii(std::string_view text);

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_TEXT_SCAN_H_
