// SPDX-License-Identifier: Apache-2.0
#include "executor/sim/sweep.h"

#include <fmt/format.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <thread>

#include "executor/sim/random.h"

namespace biimaps::executor::sim {

uint64_t TrialSeed(uint64_t sweep_seed, uint32_t trial) {
  return Mix64(sweep_seed * 0x100000001B3ull + trial) >> 1;  // fits int64
}

size_t RowCount(const SweepSpec& spec) {
  return spec.systems.size() * spec.vehicles.size() * spec.comms.size() *
         spec.trials;
}

std::pair<size_t, size_t> ShardRows(size_t rows, Shard shard) {
  const size_t count = std::max<uint32_t>(shard.count, 1);
  return {rows * shard.index / count, rows * (shard.index + 1) / count};
}

std::pair<size_t, size_t> ShardRange(const SweepSpec& spec, Shard shard) {
  return ShardRows(RowCount(spec), shard);
}

namespace {

// Row i in the fixed order: system, vehicles, comm, trial (fastest).
SweepRow RowKey(const SweepSpec& spec, size_t i) {
  SweepRow row;
  row.trial = static_cast<uint32_t>(i % spec.trials) + 1;
  i /= spec.trials;
  row.comm = spec.comms[i % spec.comms.size()];
  i /= spec.comms.size();
  row.vehicles = spec.vehicles[i % spec.vehicles.size()];
  i /= spec.vehicles.size();
  row.system = spec.systems[i];
  row.seed = TrialSeed(spec.seed, row.trial);
  return row;
}

// A reference run (the expected time) is honest: no adversary.
SimConfig ConfigOf(const SweepSpec& spec, const SweepRow& row, bool reference) {
  SimConfig c = spec.base;
  c.system = row.system;
  c.vehicles = row.vehicles;
  c.comm = row.comm;
  c.seed = row.seed;
  return reference ? ReferenceConfig(c) : c;
}

struct Task {
  SweepRow row;
  bool reference = false;
  // Unset until the task ran.
  std::optional<StatusOr<RunResult>> result;
};

// Runs every task on `jobs` threads; each task's result lands in its own
// slot, so the order of completion does not matter.
void RunTasks(const Plan& plan, const SweepSpec& spec, std::vector<Task>& tasks,
              unsigned jobs, const SweepProgress& progress) {
  std::atomic<size_t> next{0};
  std::atomic<size_t> done{0};
  auto work = [&] {
    for (size_t i = next++; i < tasks.size(); i = next++) {
      tasks[i].result = Simulate(
          plan, ConfigOf(spec, tasks[i].row, tasks[i].reference), nullptr);
      ++done;
    }
  };
  if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(
      std::min<size_t>(jobs, std::max<size_t>(tasks.size(), 1)));
  std::vector<std::thread> threads;
  threads.reserve(jobs);
  for (unsigned j = 0; j < jobs; ++j) threads.emplace_back(work);
  while (progress && done.load() < tasks.size()) {
    progress(done.load(), tasks.size());
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (std::thread& t : threads) t.join();
  if (progress) progress(tasks.size(), tasks.size());
}

}  // namespace

namespace {

// The runs a shard needs, each configuration once.
// With an adversary, a reference run differs from the grid's biimaps
// run at 100 % comms; without one they are the same run, made once.
class TaskList {
 public:
  explicit TaskList(bool adversary) : adversary_(adversary) {}
  size_t Add(const SweepRow& row, bool reference = false) {
    auto [it, fresh] =
        index_.emplace(KeyOf(row, reference && adversary_), tasks.size());
    if (fresh) tasks.push_back(Task{row, reference, std::nullopt});
    return it->second;
  }
  [[nodiscard]] const Task& Find(const SweepRow& row, bool reference) const {
    return tasks[index_.at(KeyOf(row, reference && adversary_))];
  }
  std::vector<Task> tasks;

 private:
  using Key = std::tuple<int, uint32_t, double, uint32_t, bool>;
  static Key KeyOf(const SweepRow& row, bool honest) {
    return {static_cast<int>(row.system), row.vehicles, row.comm, row.trial,
            honest};
  }
  bool adversary_;
  std::map<Key, size_t> index_;
};

// The run whose time sets t: biimaps at 100 % comms, same fleet and trial.
SweepRow Reference(const SweepSpec& spec, uint32_t vehicles, uint32_t trial) {
  SweepRow row;
  row.system = System::kBiimaps;
  row.vehicles = vehicles;
  row.comm = 1.0;
  row.trial = trial;
  row.seed = TrialSeed(spec.seed, trial);
  return row;
}

}  // namespace

StatusOr<std::vector<SweepRow>> RunSweep(const Plan& plan,
                                         const SweepSpec& spec, Shard shard,
                                         unsigned jobs,
                                         const SweepProgress& progress) {
  const auto [first, last] = ShardRange(spec, shard);
  std::set<uint32_t> sizes;
  for (size_t i = first; i < last; ++i) sizes.insert(RowKey(spec, i).vehicles);
  TaskList list(spec.base.spoof > 0 || spec.base.replay > 0);
  for (uint32_t n : sizes) {
    for (uint32_t trial = 1; trial <= spec.trials; ++trial) {
      list.Add(Reference(spec, n, trial), true);
    }
  }
  std::vector<size_t> row_tasks;
  for (size_t i = first; i < last; ++i) {
    row_tasks.push_back(list.Add(RowKey(spec, i)));
  }
  RunTasks(plan, spec, list.tasks, jobs, progress);
  for (const Task& task : list.tasks) {
    const StatusOr<RunResult>& result = task.result.value();
    if (!result.ok()) return result.status();
    if (!result->invariant_violation.empty()) {
      return Status(
          StatusCode::kInvalidArgument,
          fmt::format("{} with {} vehicles, comm {}, trial {} (seed {}): {}",
                      SystemName(task.row.system), task.row.vehicles,
                      task.row.comm, task.row.trial, task.row.seed,
                      result->invariant_violation));
    }
  }
  // The expected time: the mean over the reference runs that finished (a
  // timed-out run's time is only a lower bound); none finished: undefined.
  std::map<uint32_t, std::optional<double>> expected;
  for (uint32_t n : sizes) {
    double sum = 0;
    uint32_t finished = 0;
    for (uint32_t trial = 1; trial <= spec.trials; ++trial) {
      const RunResult& ref =
          list.Find(Reference(spec, n, trial), true).result->value();
      if (ref.timed_out) continue;
      sum += ref.time_s;
      ++finished;
    }
    if (finished > 0) expected[n] = sum / finished;
  }
  std::vector<SweepRow> rows;
  rows.reserve(row_tasks.size());
  for (size_t t : row_tasks) {
    SweepRow row = list.tasks[t].row;
    row.run = list.tasks[t].result->value();
    row.expected_time_s = expected[row.vehicles];
    row.scores = Score(row.run, row.expected_time_s);
    rows.push_back(row);
  }
  return rows;
}

SweepSummary Summarize(const std::vector<SweepRow>& rows) {
  SweepSummary summary;
  std::set<uint32_t> undefined;
  for (const SweepRow& row : rows) {
    ++summary.runs;
    if (row.run.timed_out) ++summary.timed_out;
    if (!row.expected_time_s) undefined.insert(row.vehicles);
  }
  summary.no_reference.assign(undefined.begin(), undefined.end());
  return summary;
}

namespace {

// An empty field for an undefined value: what CSV readers (pandas, R,
// spreadsheets) take as missing.
std::string Field(const std::optional<double>& value, int precision) {
  return value ? fmt::format("{:.{}f}", *value, precision) : std::string();
}

}  // namespace

std::string SweepCsvLine(const SweepRow& row) {
  return fmt::format(
      "{},{},{:.2f},{},{},{:.1f},{},{},{:.4f},{:.4f},{:.4f},{}\n",
      SystemName(row.system), row.vehicles, row.comm, row.trial, row.seed,
      row.run.time_s, row.run.timed_out ? 1 : 0, Field(row.scores.t, 4),
      row.scores.r, row.scores.m, row.scores.x,
      Field(row.scores.efficiency, 2));
}

std::vector<EfficiencyPoint> PointsOf(const std::vector<SweepRow>& rows) {
  std::vector<EfficiencyPoint> points;
  points.reserve(rows.size());
  for (const SweepRow& row : rows) {
    if (!row.scores.efficiency) continue;  // undefined: nothing to plot
    // As the CSV has it, so a chart drawn from the CSV (--from) is the
    // same bytes as one drawn from the sweep.
    const std::string e = fmt::format("{:.2f}", *row.scores.efficiency);
    double efficiency = 0;
    std::from_chars(e.data(), e.data() + e.size(), efficiency);
    points.push_back(EfficiencyPoint{std::string(SystemName(row.system)),
                                     row.vehicles, row.comm, efficiency});
  }
  return points;
}

namespace {

std::vector<std::string_view> SplitCommas(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  for (size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == ',') {
      fields.push_back(line.substr(start, i - start));
      start = i + 1;
    }
  }
  return fields;
}

// The layout before the timed_out column.
constexpr std::string_view kOldSweepCsvHeader =
    "system,vehicles,comm,trial,seed,time_s,t,r,m,x,efficiency";

template <typename T>
bool ParseNumber(std::string_view text, T& value) {
  auto [ptr, ec] =
      std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && ptr == text.data() + text.size();
}

}  // namespace

StatusOr<std::vector<EfficiencyPoint>> ParseSweepCsv(std::string_view csv,
                                                     size_t* undefined) {
  std::vector<EfficiencyPoint> points;
  if (undefined != nullptr) *undefined = 0;
  size_t line_no = 0;
  while (!csv.empty()) {
    const size_t end = csv.find('\n');
    std::string_view line = csv.substr(0, end);
    csv = end == std::string_view::npos ? std::string_view()
                                        : csv.substr(end + 1);
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line == kSweepCsvHeader || line == kOldSweepCsvHeader ||
        line.front() == '#') {  // '#': the line of a part (sweep_parts.h)
      continue;
    }
    const std::vector<std::string_view> f = SplitCommas(line);
    EfficiencyPoint p;
    const bool fields = f.size() == 12 || f.size() == 11;
    const std::string_view e = fields ? f.back() : std::string_view();
    if (!fields || !ParseSystem(f[0]) || !ParseNumber(f[1], p.vehicles) ||
        !ParseNumber(f[2], p.comm) ||
        (f.size() == 12 && f[6] != "0" && f[6] != "1") ||
        (!e.empty() &&
         (!ParseNumber(e, p.efficiency) || !std::isfinite(p.efficiency))) ||
        (e.empty() && f.size() == 11)) {
      return Status(
          StatusCode::kBadFormat,
          fmt::format("line {}: not a row of '{}'", line_no, kSweepCsvHeader));
    }
    if (e.empty()) {  // efficiency undefined: not a point
      if (undefined != nullptr) ++*undefined;
      continue;
    }
    p.system = std::string(f[0]);
    points.push_back(std::move(p));
  }
  return points;
}

}  // namespace biimaps::executor::sim
