// SPDX-License-Identifier: Apache-2.0
// The one rule for the files a command writes (docs/security.md, "Output
// files"), checked before the command runs: an output path is never
// empty (`-o ''` would otherwise mean "the default") and never the file
// of an input (`compile plan.xml -o plan.xml` would replace the plan).
#ifndef BIIMAPS_CLI_OUTPUT_PATHS_H_
#define BIIMAPS_CLI_OUTPUT_PATHS_H_

#include <optional>
#include <span>
#include <string>

namespace biimaps::cli {

// Why `output`, given to `option` ("-o", "--log"), may not be written by
// a command that reads `inputs`; nullopt when it may. "The file of an
// input" is by identity (device and inode, following symbolic links), so
// another spelling of the path, a link or a hard link is caught too.
[[nodiscard]] std::optional<std::string> OutputPathProblem(
    const std::string& option, const std::string& output,
    std::span<const std::string> inputs);

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_OUTPUT_PATHS_H_
