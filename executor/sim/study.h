// SPDX-License-Identifier: Apache-2.0
// A study: the sweep of the paper's experiment run on many plans (a
// generated family, executor/sim/mcm_family.h, or any plans), one RunSweep
// per plan with its own expected times, and every system x fleet size x
// comm cell summarised across plans and trials. The plans are the
// clusters of the statistics (docs/experiment.md, "A family of generated
// plans"): a cell's mean is the mean of the plans' trial means, and its
// 95 % confidence interval comes from the t distribution with plans - 1
// degrees of freedom over those plan means, so the variance between plans
// counts. Results never depend on the thread count.
#ifndef BIIMAPS_EXECUTOR_SIM_STUDY_H_
#define BIIMAPS_EXECUTOR_SIM_STUDY_H_

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "compiler/plan.h"
#include "executor/sim/chart.h"
#include "executor/sim/simulation.h"
#include "executor/sim/sweep.h"

namespace biimaps::executor::sim {

// A plan of the study and the label its rows carry (a file name, or a
// family member's name).
struct StudyPlan {
  std::string label;
  Plan plan;
};

// The grid every plan is swept over; `seed` is the study's, and plan i
// sweeps with PlanSweepSeed(seed, i).
struct StudySpec {
  std::vector<System> systems;
  std::vector<uint32_t> vehicles;
  std::vector<double> comms;
  uint32_t trials = 10;
  uint64_t seed = 1;
  SimConfig base;
};

// The sweep seed of plan `index` (from 0): independent draws per plan, so
// that the plans are independent clusters (a shared seed would give every
// plan the same channel and motion noise).
uint64_t PlanSweepSeed(uint64_t study_seed, size_t index);

// The mean of clustered data and its 95 % confidence interval, clusters
// taken as the independent units.
struct ClusteredMean {
  uint32_t clusters = 0;  // non-empty clusters
  uint32_t n = 0;         // observations in them
  double mean = 0;        // mean of the cluster means
  // Standard deviation of the cluster means and the interval's half
  // width, t(0.975, clusters - 1) * sd / sqrt(clusters): undefined (nullopt)
  // with fewer than two clusters.
  std::optional<double> sd;
  std::optional<double> half_width;
};
// Empty clusters are ignored; no clusters at all give clusters == 0.
ClusteredMean ClusteredMeanCi(const std::vector<std::vector<double>>& clusters);

// One system x vehicles x comm cell over every plan and trial.
struct StudyCell {
  System system = System::kBiimaps;
  uint32_t vehicles = 0;
  double comm = 0;
  ClusteredMean efficiency;  // clusters = plans, n = runs
  double time_s = 0;         // means over the runs
  double t = 0;              // over the runs whose t is defined
  double r = 0;
  double m = 0;
  double x = 0;
  uint32_t timed_out = 0;  // runs that hit SimConfig::max_time_s
  // Runs without an efficiency: no reference run of their plan and fleet
  // size finished, so the expected time is undefined (left out of the
  // efficiency's mean and interval).
  uint32_t undefined = 0;
};

struct StudyResult {
  std::vector<std::string> labels;          // per plan
  std::vector<std::vector<SweepRow>> rows;  // per plan, in sweep order
  std::vector<StudyCell> cells;  // in sweep order: system, vehicles, comm
};

// Called from the calling thread: plan `plan` (from 0) of `plans` is at
// run `done` of `total`.
using StudyProgress =
    std::function<void(size_t plan, size_t plans, size_t done, size_t total)>;

// Sweeps every plan in turn on `jobs` threads (0: one per core). RunSweep's
// failure, its message prefixed with the plan's label ("a.xml: ..."), when
// a run cannot be set up.
StatusOr<StudyResult> RunStudy(const std::vector<StudyPlan>& plans,
                               const StudySpec& spec, unsigned jobs,
                               const StudyProgress& progress);

// Sweeps plans[i] with PlanSweepSeed(spec.seed, first_index + i): the
// plans first_index... of a larger study, as one shard of it runs them.
// The labels and rows of the result; its cells are empty (summarise the
// whole study's rows with SummariseStudy).
StatusOr<StudyResult> RunStudyPlans(const std::vector<StudyPlan>& plans,
                                    const StudySpec& spec, size_t first_index,
                                    unsigned jobs,
                                    const StudyProgress& progress);

// The cells of per-plan sweep rows (every plan swept over the same grid).
std::vector<StudyCell> SummariseStudy(
    const std::vector<std::vector<SweepRow>>& rows);

inline constexpr std::string_view kStudyCsvHeader =
    "system,vehicles,comm,plans,runs,mean,ci_low,ci_high,plan_sd,time_s,t,r,"
    "m,x,timed_out,undefined";
// The summary CSV with its header; ci_low, ci_high and plan_sd are empty
// when a cell has one plan.
std::string StudySummaryCsv(const std::vector<StudyCell>& cells);
// Every run: "plan," and the sweep's columns (kSweepCsvHeader), the label
// quoted when it holds a comma, quote or newline.
std::string StudyRunsCsv(const StudyResult& result);
// An aligned text table of the cells, with a line on the method.
std::string StudyTable(const std::vector<StudyCell>& cells);
// The cells as the chart draws them (n = plans; no band with one plan).
std::vector<EfficiencyCell> StudyChartCells(
    const std::vector<StudyCell>& cells);

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_STUDY_H_
