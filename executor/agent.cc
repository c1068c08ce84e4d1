// SPDX-License-Identifier: Apache-2.0
#include "executor/agent.h"

namespace biimaps::executor {

std::optional<NodeIndex> Agent::Decide(double now, const Vec3& position) {
  board_.PredictDue(now);
  board_.PredictIdle(now, self());
  std::optional<NodeIndex> current = board_.CurrentOf(self());
  if (current && !board_.ShouldKeep(*current)) {
    // Given up for a leaf of a preferred alternative, or lost.
    const std::optional<NodeIndex> preferred =
        board_.PreferredAlternative(*current);
    board_.Stop(now, preferred.value_or(kNone));
    current.reset();
  }
  if (current && !board_.graph().node(*current).in_floating &&
      !board_.state().floating_candidates().empty()) {
    // Safety first: a floating goal that applies preempts.
    const std::optional<NodeIndex> pick = board_.SelectGoal(self(), position);
    if (pick && board_.graph().node(*pick).in_floating) {
      board_.Stop(now);
      board_.Start(*pick, now, position);
      current = pick;
    }
  }
  if (!current && board_.revision() != idle_revision_) {
    current = board_.SelectGoal(self(), position);
    if (current) {
      board_.Start(*current, now, position);
    } else {
      idle_revision_ = board_.revision();
    }
  }
  board_.PredictIdle(now, board_.vehicles());
  return board_.CurrentOf(self());
}

}  // namespace biimaps::executor
