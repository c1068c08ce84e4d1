// SPDX-License-Identifier: Apache-2.0
// The Reporter every check reports through: lint::Lint's use of the one
// filter (lint/filter.h). Codes disabled on the command line are dropped
// and not counted; findings attributed to a goal whose suppress attribute
// lists their code are counted as suppressed instead of reported.
//
// Attribution: a check names the goal whose element holds the finding's
// primary location (the goal itself, or its dependency, constraint,
// condition or operation). Findings about things outside any goal (a
// vehicle of the fleet) pass kNone and cannot be suppressed.
#ifndef BIIMAPS_LINT_REPORTER_H_
#define BIIMAPS_LINT_REPORTER_H_

#include <cstddef>
#include <span>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "lint/filter.h"

namespace biimaps::lint {

class Reporter {
 public:
  Reporter(const Plan& plan, std::span<const Code> disabled,
           DiagnosticSink& sink);

  // True when `code` is disabled: checks whose codes are all disabled are
  // not run at all.
  [[nodiscard]] bool Disabled(Code code) const {
    return filter_.Disabled(code);
  }

  // Reports `diagnostic`, attributed to goal `owner` (or kNone).
  void Report(GoalIndex owner, Diagnostic diagnostic);

  [[nodiscard]] size_t suppressed() const { return suppressed_; }
  [[nodiscard]] size_t reported() const { return reported_; }

 private:
  const Plan& plan_;
  Filter filter_;
  DiagnosticSink& sink_;
  size_t suppressed_ = 0;
  size_t reported_ = 0;
};

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_REPORTER_H_
