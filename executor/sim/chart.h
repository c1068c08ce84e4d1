// SPDX-License-Identifier: Apache-2.0
// The chart of a sweep, as the paper's Figures 4-6 draw it: efficiency
// against communication success, one line per system, one panel per
// fleet size, and a shaded 95 % confidence band around each mean (Student
// t over the trials). An SVG written by hand: no plotting library.
#ifndef BIIMAPS_EXECUTOR_SIM_CHART_H_
#define BIIMAPS_EXECUTOR_SIM_CHART_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "executor/sim/sweep.h"

namespace biimaps::executor::sim {

// One (system, vehicles, comm) cell over its trials.
struct EfficiencyCell {
  std::string system;
  uint32_t vehicles = 0;
  double comm = 0;
  uint32_t n = 0;
  double mean = 0;
  double half_width = 0;  // of the 95 % confidence interval of the mean
};

// Cells ordered by system (first appearance), vehicles, comm descending.
std::vector<EfficiencyCell> Aggregate(
    const std::vector<EfficiencyPoint>& points);

// t(0.975, df): exact table up to 30, a Cornish-Fisher expansion above.
double StudentT975(uint32_t df);

// The whole SVG document.
std::string EfficiencyChartSvg(const std::vector<EfficiencyPoint>& points,
                               std::string_view title);

// The same chart of cells aggregated elsewhere (biimaps study: means and
// intervals across plans, executor/sim/study.h), in Aggregate's order;
// `note` ends the legend, saying what the lines and bands are.
std::string EfficiencyCellsChartSvg(const std::vector<EfficiencyCell>& cells,
                                    std::string_view title,
                                    std::string_view note);

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_CHART_H_
