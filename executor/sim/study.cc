// SPDX-License-Identifier: Apache-2.0
#include "executor/sim/study.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "executor/sim/random.h"

namespace biimaps::executor::sim {

uint64_t PlanSweepSeed(uint64_t study_seed, size_t index) {
  return Mix64(Mix64(study_seed ^ 0x5354554459ull) + index) >> 1;
}

ClusteredMean ClusteredMeanCi(
    const std::vector<std::vector<double>>& clusters) {
  ClusteredMean out;
  std::vector<double> means;
  for (const std::vector<double>& c : clusters) {
    if (c.empty()) continue;
    double sum = 0;
    for (double v : c) sum += v;
    means.push_back(sum / static_cast<double>(c.size()));
    out.n += static_cast<uint32_t>(c.size());
  }
  out.clusters = static_cast<uint32_t>(means.size());
  if (means.empty()) return out;
  double sum = 0;
  for (double v : means) sum += v;
  const auto k = static_cast<double>(means.size());
  out.mean = sum / k;
  if (means.size() < 2) return out;  // one plan says nothing of the spread
  double ss = 0;
  for (double v : means) ss += (v - out.mean) * (v - out.mean);
  out.sd = std::sqrt(ss / (k - 1));
  out.half_width = StudentT975(out.clusters - 1) * *out.sd / std::sqrt(k);
  return out;
}

StatusOr<StudyResult> RunStudyPlans(const std::vector<StudyPlan>& plans,
                                    const StudySpec& spec, size_t first_index,
                                    unsigned jobs,
                                    const StudyProgress& progress) {
  StudyResult result;
  for (size_t i = 0; i < plans.size(); ++i) {
    SweepSpec sweep;
    sweep.systems = spec.systems;
    sweep.vehicles = spec.vehicles;
    sweep.comms = spec.comms;
    sweep.trials = spec.trials;
    sweep.seed = PlanSweepSeed(spec.seed, first_index + i);
    sweep.base = spec.base;
    SweepProgress step;
    if (progress) {
      step = [&](size_t done, size_t total) {
        progress(i, plans.size(), done, total);
      };
    }
    StatusOr<std::vector<SweepRow>> rows =
        RunSweep(plans[i].plan, sweep, Shard{}, jobs, step);
    if (!rows.ok()) {
      return Status(rows.status().code(),
                    plans[i].label + ": " + rows.status().message());
    }
    result.labels.push_back(plans[i].label);
    result.rows.push_back(std::move(*rows));
  }
  return result;
}

StatusOr<StudyResult> RunStudy(const std::vector<StudyPlan>& plans,
                               const StudySpec& spec, unsigned jobs,
                               const StudyProgress& progress) {
  StatusOr<StudyResult> result = RunStudyPlans(plans, spec, 0, jobs, progress);
  if (result.ok()) result->cells = SummariseStudy(result->rows);
  return result;
}

namespace {

using CellKey = std::tuple<int, uint32_t, double>;

CellKey KeyOf(const SweepRow& row) {
  return {static_cast<int>(row.system), row.vehicles, row.comm};
}

// A cell's runs as they are gathered: efficiencies per plan, sums of the
// rest.
struct Gathered {
  StudyCell cell;
  std::vector<std::vector<double>> efficiency;  // per plan
  uint32_t runs = 0;
  uint32_t scored = 0;  // runs with a defined t
};

void Add(const SweepRow& row, size_t plan, Gathered& g) {
  if (g.efficiency.size() <= plan) g.efficiency.resize(plan + 1);
  // A run whose expected time is undefined (no reference run of its plan
  // and fleet size finished) has no efficiency: it is left out of the
  // mean and counted.
  if (row.scores.efficiency) {
    g.efficiency[plan].push_back(*row.scores.efficiency);
  } else {
    ++g.cell.undefined;
  }
  if (row.scores.t) {
    g.cell.t += *row.scores.t;
    ++g.scored;
  }
  g.cell.time_s += row.run.time_s;
  g.cell.r += row.scores.r;
  g.cell.m += row.scores.m;
  g.cell.x += row.scores.x;
  if (row.run.timed_out) ++g.cell.timed_out;
  ++g.runs;
}

}  // namespace

std::vector<StudyCell> SummariseStudy(
    const std::vector<std::vector<SweepRow>>& rows) {
  std::map<CellKey, size_t> index;
  std::vector<Gathered> gathered;
  for (size_t p = 0; p < rows.size(); ++p) {
    for (const SweepRow& row : rows[p]) {
      auto [it, fresh] = index.emplace(KeyOf(row), gathered.size());
      if (fresh) {
        gathered.emplace_back();
        gathered.back().cell.system = row.system;
        gathered.back().cell.vehicles = row.vehicles;
        gathered.back().cell.comm = row.comm;
      }
      Add(row, p, gathered[it->second]);
    }
  }
  std::vector<StudyCell> cells;
  cells.reserve(gathered.size());
  for (Gathered& g : gathered) {
    StudyCell cell = g.cell;
    const double n = g.runs;
    cell.time_s /= n;
    cell.t = g.scored > 0 ? cell.t / g.scored : 0;
    cell.r /= n;
    cell.m /= n;
    cell.x /= n;
    cell.efficiency = ClusteredMeanCi(g.efficiency);
    cells.push_back(cell);
  }
  return cells;
}

namespace {

std::string Optional(const std::optional<double>& v, int precision) {
  return v ? fmt::format("{:.{}f}", *v, precision) : std::string();
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string StudySummaryCsv(const std::vector<StudyCell>& cells) {
  std::string csv = std::string(kStudyCsvHeader) + '\n';
  for (const StudyCell& c : cells) {
    const ClusteredMean& e = c.efficiency;
    const std::optional<double> lo =
        e.half_width ? std::optional(e.mean - *e.half_width) : std::nullopt;
    const std::optional<double> hi =
        e.half_width ? std::optional(e.mean + *e.half_width) : std::nullopt;
    const std::optional<double> mean =
        e.clusters > 0 ? std::optional(e.mean) : std::nullopt;
    csv += fmt::format(
        "{},{},{:.2f},{},{},{},{},{},{},{:.1f},{:.4f},{:.4f},{:.4f},{:.4f},"
        "{},{}\n",
        SystemName(c.system), c.vehicles, c.comm, e.clusters, e.n,
        Optional(mean, 2), Optional(lo, 2), Optional(hi, 2), Optional(e.sd, 2),
        c.time_s, c.t, c.r, c.m, c.x, c.timed_out, c.undefined);
  }
  return csv;
}

std::string StudyRunsCsv(const StudyResult& result) {
  std::string csv = "plan," + std::string(kSweepCsvHeader) + '\n';
  for (size_t p = 0; p < result.rows.size(); ++p) {
    const std::string label = CsvField(result.labels[p]) + ',';
    for (const SweepRow& row : result.rows[p]) {
      csv += label + SweepCsvLine(row);
    }
  }
  return csv;
}

std::string StudyTable(const std::vector<StudyCell>& cells) {
  std::string out = fmt::format(
      "{:<11} {:>4} {:>5} {:>5} {:>6} {:>7}  {:<17} {:>7} {:>6} {:>6} {:>6} "
      "{:>6} {:>9}\n",
      "system", "AUVs", "comm", "plans", "runs", "mean", "95% CI", "time_s",
      "t", "r", "m", "x", "timed out");
  bool undefined = false;
  bool no_reference = false;
  bool some_undefined = false;
  for (const StudyCell& c : cells) {
    some_undefined = some_undefined || c.undefined > 0;
    const ClusteredMean& e = c.efficiency;
    std::string ci = "n/a (1 plan)";
    std::string mean = fmt::format("{:.2f}", e.mean);
    if (e.clusters == 0) {
      mean = "n/a";
      ci = "n/a (no reference)";
      no_reference = true;
    } else if (e.half_width) {
      ci = fmt::format("[{:.2f}, {:.2f}]", e.mean - *e.half_width,
                       e.mean + *e.half_width);
    } else {
      undefined = true;
    }
    out += fmt::format(
        "{:<11} {:>4} {:>5.2f} {:>5} {:>6} {:>7}  {:<17} {:>7.1f} {:>6.3f} "
        "{:>6.3f} {:>6.3f} {:>6.3f} {:>9}\n",
        SystemName(c.system), c.vehicles, c.comm, e.clusters, e.n, mean, ci,
        c.time_s, c.t, c.r, c.m, c.x, c.timed_out);
  }
  out +=
      "mean: of the plans' trial means; 95% CI: t distribution over the plan "
      "means (plans - 1 degrees of freedom)\n";
  if (some_undefined) {
    out +=
        "runs whose plan had no finished reference run (biimaps, 100 % "
        "comms) have no efficiency and are left out of mean and interval\n";
  }
  if (no_reference) {
    out += "n/a (no reference): no run of the cell has an efficiency\n";
  }
  if (undefined) {
    out +=
        "a cell with one plan has no interval: the spread between plans "
        "is unknown\n";
  }
  return out;
}

std::vector<EfficiencyCell> StudyChartCells(
    const std::vector<StudyCell>& cells) {
  std::vector<EfficiencyCell> out;
  out.reserve(cells.size());
  for (const StudyCell& c : cells) {
    out.push_back(EfficiencyCell{std::string(SystemName(c.system)), c.vehicles,
                                 c.comm, c.efficiency.clusters,
                                 c.efficiency.mean,
                                 c.efficiency.half_width.value_or(0)});
  }
  // Aggregate's order, which the chart's bands need (a line runs along
  // the comm levels), whatever order --comm listed them in.
  std::vector<std::string> systems;
  for (const EfficiencyCell& c : out) {
    if (std::find(systems.begin(), systems.end(), c.system) == systems.end())
      systems.push_back(c.system);
  }
  auto rank = [&](const EfficiencyCell& c) {
    return std::make_tuple(
        std::find(systems.begin(), systems.end(), c.system) - systems.begin(),
        c.vehicles, -c.comm);
  };
  std::stable_sort(out.begin(), out.end(),
                   [&](const EfficiencyCell& a, const EfficiencyCell& b) {
                     return rank(a) < rank(b);
                   });
  return out;
}

}  // namespace biimaps::executor::sim
