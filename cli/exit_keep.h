// SPDX-License-Identifier: Apache-2.0
// The last plan a command built, kept until the process ends and never
// destroyed: `lint` and `compile` hand it over as their last act, so the
// process exits without freeing it piece by piece (docs/design.md,
// "Layering").
#ifndef BIIMAPS_CLI_EXIT_KEEP_H_
#define BIIMAPS_CLI_EXIT_KEEP_H_

#include <memory>

#include "compiler/plan.h"

namespace biimaps::cli {

// Keeps `plan` in the one slot; the plan kept before (an earlier command
// run in the same process, as the CLI tests run them) is released then.
// The slot is reachable from a static until exit, so LeakSanitizer does
// not count what it holds as leaked. Only for the command's last act:
// libraries keep their ordinary ownership.
void KeepUntilExit(std::shared_ptr<const Plan> plan);
void KeepUntilExit(Plan plan);

// The plan kept now; nullptr when there is none (tests).
[[nodiscard]] const Plan* KeptUntilExit();

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_EXIT_KEEP_H_
