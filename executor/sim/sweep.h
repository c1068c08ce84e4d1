// SPDX-License-Identifier: Apache-2.0
// The paper's experiment as a batch: every system x fleet size x comm
// level x trial, each a seeded Simulate run, scored against the expected
// time (docs/experiment.md, "The metrics": the mean biimaps time at 100 %
// comms for that fleet size over the same trials' runs that finished;
// undefined when none did). Rows are numbered in one fixed order
// (system, vehicles, comm, trial); results never depend on how many
// threads ran them, and shard I of N is a contiguous slice of the rows,
// so shard outputs concatenated in order are the whole sweep.
#ifndef BIIMAPS_EXECUTOR_SIM_SWEEP_H_
#define BIIMAPS_EXECUTOR_SIM_SWEEP_H_

#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "executor/sim/simulation.h"

namespace biimaps::executor::sim {

struct SweepSpec {
  std::vector<System> systems;
  std::vector<uint32_t> vehicles;
  std::vector<double> comms;
  uint32_t trials = 10;
  uint64_t seed = 1;
  SimConfig base;  // everything else (mines, periods, ...)
};

struct Shard {
  uint32_t index = 0;  // 0 <= index < count
  uint32_t count = 1;
};

struct SweepRow {
  System system = System::kBiimaps;
  uint32_t vehicles = 0;
  double comm = 1;
  uint32_t trial = 1;  // from 1
  uint64_t seed = 0;   // of this run
  RunResult run;
  Scores scores;
  std::optional<double> expected_time_s;  // of its fleet size
};

// The seed of trial `trial` (from 1): the same for every system, fleet
// size and comm level, so they meet the same mines.
uint64_t TrialSeed(uint64_t sweep_seed, uint32_t trial);

size_t RowCount(const SweepSpec& spec);
// Rows [first, last) of shard `shard` of `rows` rows: I * rows / N to
// (I + 1) * rows / N, so the shards partition the rows in order.
std::pair<size_t, size_t> ShardRows(size_t rows, Shard shard);
// Rows [first, last) of shard `shard` of the sweep.
std::pair<size_t, size_t> ShardRange(const SweepSpec& spec, Shard shard);

// Called from the calling thread while the sweep runs.
using SweepProgress = std::function<void(size_t done, size_t total)>;

// Runs the shard's rows on `jobs` threads (0: one per core). Simulate's
// failure when a run cannot be set up (vehicles out of range, ...);
// kInvalidArgument naming the run when one breaks an invariant.
StatusOr<std::vector<SweepRow>> RunSweep(const Plan& plan,
                                         const SweepSpec& spec, Shard shard,
                                         unsigned jobs,
                                         const SweepProgress& progress);

inline constexpr std::string_view kSweepCsvHeader =
    "system,vehicles,comm,trial,seed,time_s,timed_out,t,r,m,x,efficiency";
// One CSV line (with '\n'); numbers in fixed precision; timed_out is 0 or
// 1; t and efficiency are empty fields when undefined.
std::string SweepCsvLine(const SweepRow& row);

// The parts of a CSV row the chart needs.
struct EfficiencyPoint {
  std::string system;
  uint32_t vehicles = 0;
  double comm = 0;
  double efficiency = 0;
};
// Parses a sweep CSV (header optional, repeated headers from concatenated
// shards and '#' lines, such as the line of a part, skipped; rows of the layout
// before timed_out, 11 fields, are read too). Rows whose efficiency is
// undefined (empty) give no point; *undefined, when given, counts them.
// kBadFormat, its message naming the line, on a bad row.
StatusOr<std::vector<EfficiencyPoint>> ParseSweepCsv(
    std::string_view csv, size_t* undefined = nullptr);
// The rows' points, efficiency rounded as the CSV prints it; rows whose
// efficiency is undefined give none.
std::vector<EfficiencyPoint> PointsOf(const std::vector<SweepRow>& rows);

// What a reader of the CSV should know first.
struct SweepSummary {
  size_t runs = 0;
  size_t timed_out = 0;                // runs that hit the time limit
  std::vector<uint32_t> no_reference;  // fleet sizes with t undefined
};
SweepSummary Summarize(const std::vector<SweepRow>& rows);

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_SWEEP_H_
