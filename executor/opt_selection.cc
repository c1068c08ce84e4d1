// SPDX-License-Identifier: Apache-2.0
// The mission-cost planner (docs/executor.md, "Mission-cost selection"):
// cheapest insertion of the remaining jobs into one route per vehicle,
// tried once per candidate for the selecting vehicle's next goal.
#include "executor/opt_selection.h"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace biimaps::executor {

std::string_view SelectionPolicyName(SelectionPolicy policy) {
  return policy == SelectionPolicy::kMissionCost ? "mission-cost" : "greedy";
}

std::optional<SelectionPolicy> ParseSelectionPolicy(std::string_view name) {
  for (SelectionPolicy p :
       {SelectionPolicy::kGreedy, SelectionPolicy::kMissionCost}) {
    if (SelectionPolicyName(p) == name) return p;
  }
  return std::nullopt;
}

double JobDuration(const PlannerJob& job, const Vec3& from, double speed) {
  const double travel =
      job.here ? 0 : Distance(from, job.path.track.front()) / speed;
  return travel + TrackLength(job.path) / TrackSpeed(job.path, speed) +
         job.path.hold_s;
}

Vec3 JobEnd(const PlannerJob& job, const Vec3& from) {
  return job.here ? from : job.path.track.back();
}

namespace {

struct Route {
  std::vector<size_t> jobs;
  std::vector<Vec3> ends;  // where the vehicle is after each job
  double finish = 0;
};

struct Insertion {
  double makespan = 0;
  double delta = 0;
  size_t vehicle = 0;
  size_t at = 0;
  bool found = false;
  [[nodiscard]] bool Beats(const Insertion& o) const {
    if (!o.found) return true;
    return std::tie(makespan, delta) < std::tie(o.makespan, o.delta);
  }
};

class Planner {
 public:
  explicit Planner(const PlannerProblem& p) : p_(p) {}

  // Plans with `first` fixed as vehicle 0's next job, or with vehicle 0
  // left out (first == kNoJob); returns (makespan, total).
  std::pair<double, double> Plan(size_t first,
                                 const std::vector<size_t>& order);

 private:
  [[nodiscard]] Vec3 StartOf(size_t u, const Route& r, size_t k) const {
    return k == 0 ? p_.vehicles[u].at : r.ends[k - 1];
  }
  [[nodiscard]] double Dur(size_t u, size_t j, const Vec3& from) const {
    return JobDuration(p_.jobs[j], from, p_.vehicles[u].speed);
  }
  [[nodiscard]] bool RankFits(const Route& r, size_t k, size_t j) const;
  void Consider(size_t u, size_t j, double makespan, Insertion& best) const;
  void Insert(const Insertion& ins, size_t j);

  const PlannerProblem& p_;
  std::vector<Route> routes_;

 public:
  static constexpr size_t kNoJob = SIZE_MAX;
  bool unplanned_ = false;  // a job vehicle 0 may do went unplanned
};

bool Planner::RankFits(const Route& r, size_t k, size_t j) const {
  const uint64_t rank = p_.jobs[j].rank;
  if (k > 0 && p_.jobs[r.jobs[k - 1]].rank > rank) return false;
  return k == r.jobs.size() || rank <= p_.jobs[r.jobs[k]].rank;
}

// Every place in u's route where j may go; vehicle 0's first job is fixed.
void Planner::Consider(size_t u, size_t j, double makespan,
                       Insertion& best) const {
  const Route& r = routes_[u];
  for (size_t k = u == 0 ? 1 : 0; k <= r.jobs.size(); ++k) {
    if (!RankFits(r, k, j)) continue;
    const Vec3 from = StartOf(u, r, k);
    double delta = Dur(u, j, from);
    if (k < r.jobs.size()) {
      const Vec3 end = JobEnd(p_.jobs[j], from);
      delta += Dur(u, r.jobs[k], end) - Dur(u, r.jobs[k], from);
    }
    Insertion ins{std::max(makespan, r.finish + delta), delta, u, k, true};
    if (ins.Beats(best)) best = ins;
  }
}

void Planner::Insert(const Insertion& ins, size_t j) {
  Route& r = routes_[ins.vehicle];
  r.jobs.insert(r.jobs.begin() + static_cast<std::ptrdiff_t>(ins.at), j);
  r.ends.resize(r.jobs.size());
  for (size_t k = ins.at; k < r.jobs.size(); ++k) {
    r.ends[k] = JobEnd(p_.jobs[r.jobs[k]], StartOf(ins.vehicle, r, k));
  }
  r.finish += ins.delta;
}

std::pair<double, double> Planner::Plan(size_t first,
                                        const std::vector<size_t>& order) {
  routes_.assign(p_.vehicles.size(), Route{});
  unplanned_ = false;
  for (size_t u = 0; u < routes_.size(); ++u) {
    routes_[u].finish = p_.vehicles[u].free_at;
  }
  if (first != kNoJob) {
    Insertion fixed{0, Dur(0, first, p_.vehicles[0].at), 0, 0, true};
    Insert(fixed, first);
  }
  for (size_t j : order) {
    if (j == first) continue;
    double makespan = 0;
    for (const Route& r : routes_) makespan = std::max(makespan, r.finish);
    Insertion best;
    // Without a first job vehicle 0 takes no part (it would wait).
    for (size_t u = first == kNoJob ? 1 : 0; u < routes_.size(); ++u) {
      if (p_.can[u][j] != 0) Consider(u, j, makespan, best);
    }
    if (best.found) {
      Insert(best, j);
    } else if (p_.can[0][j] != 0) {
      unplanned_ = true;  // only vehicle 0 may do it: waiting is no plan
    }
  }
  double makespan = 0;
  double total = 0;
  for (const Route& r : routes_) {
    makespan = std::max(makespan, r.finish);
    total += r.finish;
  }
  return {makespan, total};
}

}  // namespace

namespace {

// Jobs in the order they are inserted: higher priority first, then id.
std::vector<size_t> InsertionOrder(const PlannerProblem& problem) {
  std::vector<size_t> order(problem.jobs.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const PlannerJob& x = problem.jobs[a];
    const PlannerJob& y = problem.jobs[b];
    return std::tie(x.rank, x.id) < std::tie(y.rank, y.id);
  });
  return order;
}

}  // namespace

PlannerChoice PlanMission(const PlannerProblem& problem) {
  const std::vector<size_t> order = InsertionOrder(problem);
  Planner planner(problem);
  // candidates[0] is the nearest: the greedy choice, kept unless another
  // plan is better by more than the margin (predictions of where the
  // others go are not worth a longer transit for less).
  PlannerChoice nearest;
  PlannerChoice best;
  for (size_t i = 0; i < problem.candidates.size(); ++i) {
    const size_t c = problem.candidates[i];
    const auto [makespan, total] = planner.Plan(c, order);
    const PlannerChoice here{c, makespan, total};
    if (i == 0) nearest = here;
    if (i == 0 ||
        std::tie(makespan, total) < std::tie(best.makespan, best.total)) {
      best = here;
    }
  }
  if (nearest.makespan - best.makespan <= kPlannerSwitchMarginS) best = nearest;
  // Waiting: the others do everything, and finish it sooner by more than
  // the margin than the plan in which vehicle 0 starts its choice now.
  const auto [makespan, total] = planner.Plan(Planner::kNoJob, order);
  if (!planner.unplanned_ && makespan + kPlannerWaitMarginS < best.makespan) {
    best.wait = true;
    best.makespan = makespan;
    best.total = total;
  }
  return best;
}

}  // namespace biimaps::executor
