// SPDX-License-Identifier: Apache-2.0
// The one filter of a lint run (docs/design.md, "Diagnostics"): a code
// disabled for the run (`biimaps lint --disable`) is dropped and not
// counted; a finding attributed to a goal whose `suppress` attribute lists
// its code is counted as suppressed instead of reported. lint::Lint
// applies it to the checks' findings (through its Reporter); the lint
// pipeline in cli/ applies the same filter to the front end's findings and
// to the deep check's, so every layer agrees on what a run shows.
#ifndef BIIMAPS_LINT_FILTER_H_
#define BIIMAPS_LINT_FILTER_H_

#include <span>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"

namespace biimaps::lint {

class Filter {
 public:
  enum class Verdict { kReport, kSuppress, kDrop };

  // `disabled` must outlive the filter.
  explicit Filter(std::span<const Code> disabled) : disabled_(disabled) {}

  [[nodiscard]] bool Disabled(Code code) const;
  // True when every code of `phase` is disabled: work that reports only
  // those codes (a check, the deep check) need not run.
  [[nodiscard]] bool DisablesPhase(Phase phase) const;
  // A finding of `code` attributed to goal `owner` of `plan` (kNone, or an
  // index outside the plan: no goal, cannot be suppressed): kDrop when the
  // code is disabled, kSuppress when the goal suppresses it, else kReport.
  [[nodiscard]] Verdict Judge(const Plan& plan, GoalIndex owner,
                              Code code) const;

 private:
  std::span<const Code> disabled_;
};

// Forwards every diagnostic whose code the filter does not disable. For
// findings that belong to no goal (the front end's); `filter` and `next`
// must outlive it.
class DropDisabled : public DiagnosticSink {
 public:
  DropDisabled(const Filter& filter, DiagnosticSink& next)
      : filter_(filter), next_(next) {}
  void Report(Diagnostic diagnostic) override;

 private:
  const Filter& filter_;
  DiagnosticSink& next_;
};

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_FILTER_H_
