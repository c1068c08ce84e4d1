// SPDX-License-Identifier: Apache-2.0
// Repository plans the executor tests share, loaded once per test binary
// through tests/test_plan_parse.h's LoadOk (a plan that does not load fails
// the current test, listing its diagnostics).
#ifndef BIIMAPS_TESTS_TEST_PLANS_H_
#define BIIMAPS_TESTS_TEST_PLANS_H_

#include "compiler/plan.h"
#include "tests/test_files.h"
#include "tests/test_plan_parse.h"

namespace biimaps::testing {

// plans/mcm-4auv.xml: the paper's mine-countermeasures mission, four AUVs.
inline const Plan& Mcm() {
  static const Plan plan = LoadOk(SourcePath("plans/mcm-4auv.xml"));
  return plan;
}

}  // namespace biimaps::testing

#endif  // BIIMAPS_TESTS_TEST_PLANS_H_
