// SPDX-License-Identifier: Apache-2.0
// The run functions of the registered checks (the table is in linter.cc),
// one family per file.
#ifndef BIIMAPS_LINT_CHECKS_H_
#define BIIMAPS_LINT_CHECKS_H_

#include "lint/check.h"

namespace biimaps::lint {

// cycle_check.cc: BIM201, BIM202, BIM204.
void RunCycleCheck(const LintContext& context, Reporter& reporter);
// achievability.cc: BIM203.
void RunAchievabilityCheck(const LintContext& context, Reporter& reporter);
// goal_rules.cc: BIM205-BIM208.
void RunGoalRules(const LintContext& context, Reporter& reporter);
// constraint_rules.cc: BIM209, BIM402.
void RunConstraintCheck(const LintContext& context, Reporter& reporter);
// floating_rules.cc: BIM401, BIM403, BIM404, BIM405.
void RunFloatingRules(const LintContext& context, Reporter& reporter);
// lock_rules.cc: BIM301-BIM304.
void RunLockRules(const LintContext& context, Reporter& reporter);
// operation_rules.cc: BIM501-BIM504.
void RunOperationRules(const LintContext& context, Reporter& reporter);

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_CHECKS_H_
