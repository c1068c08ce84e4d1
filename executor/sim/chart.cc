// SPDX-License-Identifier: Apache-2.0
#include "executor/sim/chart.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>

#include "compiler/xml_escape.h"

namespace biimaps::executor::sim {

double StudentT975(uint32_t df) {
  static constexpr std::array<double, 30> kTable = {
      12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
      2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
      2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df == 0) return 0;
  if (df <= kTable.size()) return kTable[df - 1];
  const double z = 1.959964;
  const double d = df;
  return z + (z * z * z + z) / (4 * d) +
         (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / (96 * d * d);
}

std::vector<EfficiencyCell> Aggregate(
    const std::vector<EfficiencyPoint>& points) {
  std::vector<std::string> order;
  std::map<std::tuple<size_t, uint32_t, double>, std::vector<double>> cells;
  for (const EfficiencyPoint& p : points) {
    auto it = std::find(order.begin(), order.end(), p.system);
    const size_t s = static_cast<size_t>(it - order.begin());
    if (it == order.end()) order.push_back(p.system);
    cells[{s, p.vehicles, -p.comm}].push_back(p.efficiency);
  }
  std::vector<EfficiencyCell> out;
  for (const auto& [key, values] : cells) {
    EfficiencyCell cell;
    cell.system = order[std::get<0>(key)];
    cell.vehicles = std::get<1>(key);
    cell.comm = -std::get<2>(key);
    cell.n = static_cast<uint32_t>(values.size());
    double sum = 0;
    for (double v : values) sum += v;
    cell.mean = sum / cell.n;
    double ss = 0;
    for (double v : values) ss += (v - cell.mean) * (v - cell.mean);
    if (cell.n > 1) {
      const double sd = std::sqrt(ss / (cell.n - 1));
      cell.half_width =
          StudentT975(cell.n - 1) * sd / std::sqrt(double(cell.n));
    }
    out.push_back(cell);
  }
  return out;
}

namespace {

constexpr double kPanelW = 340, kPanelH = 250;
constexpr double kLeft = 60, kTop = 60, kGap = 50, kBottom = 90;

std::string_view ColorOf(std::string_view system) {
  if (system == "biimaps") return "#1f5fbf";     // blue, as in the paper
  if (system == "biimaps-2x") return "#2e9e44";  // green
  if (system == "stoplight") return "#808080";   // gray
  return "#b05000";
}

struct Frame {
  double x0, y0;      // panel origin (top left of the plot area)
  double lo_c, hi_c;  // comm range shown (hi on the left)
  double y_max;
  [[nodiscard]] double X(double comm) const {
    if (hi_c == lo_c) return x0 + kPanelW / 2;
    return x0 + (hi_c - comm) / (hi_c - lo_c) * kPanelW;
  }
  [[nodiscard]] double Y(double e) const {
    return y0 + kPanelH - e / y_max * kPanelH;
  }
};

void Axes(const Frame& f, uint32_t vehicles, const std::vector<double>& comms,
          std::string& svg) {
  svg += fmt::format(
      "<text x=\"{:.1f}\" y=\"{:.1f}\" class=\"panel\">{} AUVs</text>\n",
      f.x0 + kPanelW / 2, f.y0 - 12, vehicles);
  for (int tick = 0; tick * 20 <= f.y_max + 1e-9; ++tick) {
    const double e = tick * 20;
    svg += fmt::format(
        "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" "
        "class=\"grid\"/>\n<text x=\"{:.1f}\" y=\"{:.1f}\" "
        "class=\"ytick\">{:.0f}</text>\n",
        f.x0, f.Y(e), f.x0 + kPanelW, f.Y(e), f.x0 - 6, f.Y(e) + 4, e);
  }
  for (double c : comms) {
    svg += fmt::format(
        "<text x=\"{:.1f}\" y=\"{:.1f}\" class=\"xtick\">{:.0f}</text>\n",
        f.X(c), f.y0 + kPanelH + 16, c * 100);
  }
  svg += fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
      "class=\"frame\"/>\n<text x=\"{:.1f}\" y=\"{:.1f}\" "
      "class=\"xlabel\">communication success (%)</text>\n",
      f.x0, f.y0, kPanelW, kPanelH, f.x0 + kPanelW / 2, f.y0 + kPanelH + 36);
}

void Series(const Frame& f, const std::vector<const EfficiencyCell*>& cells,
            std::string& svg) {
  const std::string_view color = ColorOf(cells.front()->system);
  std::string band, line, dots;
  for (const EfficiencyCell* c : cells) {
    band += fmt::format("{:.1f},{:.1f} ", f.X(c->comm),
                        f.Y(std::min(c->mean + c->half_width, f.y_max)));
  }
  for (size_t k = cells.size(); k > 0; --k) {
    const EfficiencyCell* cell = cells[k - 1];
    band += fmt::format("{:.1f},{:.1f} ", f.X(cell->comm),
                        f.Y(std::max(cell->mean - cell->half_width, 0.0)));
  }
  for (const EfficiencyCell* c : cells) {
    line += fmt::format("{:.1f},{:.1f} ", f.X(c->comm), f.Y(c->mean));
    dots += fmt::format(
        "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"2.5\" fill=\"{}\"><title>{} "
        "{:.0f}%: {:.1f} +- {:.1f} (n={})</title></circle>\n",
        f.X(c->comm), f.Y(c->mean), color, EscapeXml(c->system), c->comm * 100,
        c->mean, c->half_width, c->n);
  }
  band.pop_back();
  line.pop_back();
  svg += fmt::format(
      "<polygon points=\"{}\" fill=\"{}\" fill-opacity=\"0.18\" "
      "stroke=\"none\"/>\n<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" "
      "stroke-width=\"2\"/>\n{}",
      band, color, line, color, dots);
}

// What the cells span: panels, lines, x ticks and the y range.
struct Extent {
  std::vector<uint32_t> sizes;
  std::vector<std::string> systems;
  std::vector<double> comms;  // ascending
  double y_max = 100;
};

template <typename T>
void AddUnique(std::vector<T>& v, const T& x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

Extent ExtentOf(const std::vector<EfficiencyCell>& cells) {
  Extent e;
  double top = 100;
  for (const EfficiencyCell& c : cells) {
    AddUnique(e.sizes, c.vehicles);
    AddUnique(e.systems, c.system);
    AddUnique(e.comms, c.comm);
    top = std::max(top, c.mean + c.half_width);
  }
  std::sort(e.sizes.begin(), e.sizes.end());
  std::sort(e.comms.begin(), e.comms.end());
  e.y_max = std::ceil(top / 20) * 20;
  return e;
}

std::string Header(double width, double height, std::string_view title) {
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" "
      "height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n"
      "<style>.grid{{stroke:#dddddd}} .frame{{fill:none;stroke:#333333}} "
      ".panel{{text-anchor:middle;font-weight:bold}} "
      ".ytick{{text-anchor:end}} .xtick{{text-anchor:middle}} "
      ".xlabel{{text-anchor:middle}} .title{{font-size:15px;font-weight:bold}}"
      "</style>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{:.0f}\" y=\"24\" class=\"title\">{}</text>\n"
      "<text x=\"16\" y=\"{:.1f}\" transform=\"rotate(-90 16 {:.1f})\" "
      "text-anchor=\"middle\">efficiency e = 100 t r m x</text>\n",
      width, height, width, height, kLeft, EscapeXml(title), kTop + kPanelH / 2,
      kTop + kPanelH / 2);
}

void Legend(const std::vector<std::string>& systems, std::string_view note,
            double y, std::string& svg) {
  double x = kLeft;
  for (const std::string& system : systems) {
    svg += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"24\" height=\"10\" "
        "fill=\"{}\" fill-opacity=\"0.35\" stroke=\"{}\"/>\n"
        "<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n",
        x, y - 9, ColorOf(system), ColorOf(system), x + 30, y,
        EscapeXml(system));
    x += 140;
  }
  svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", x, y,
                     EscapeXml(note));
}

}  // namespace

std::string EfficiencyChartSvg(const std::vector<EfficiencyPoint>& points,
                               std::string_view title) {
  return EfficiencyCellsChartSvg(
      Aggregate(points), title,
      "lines: mean over trials; bands: 95% confidence interval of the mean");
}

std::string EfficiencyCellsChartSvg(const std::vector<EfficiencyCell>& cells,
                                    std::string_view title,
                                    std::string_view note) {
  const Extent e = ExtentOf(cells);
  const double panels =
      static_cast<double>(std::max<size_t>(e.sizes.size(), 1));
  const double width = kLeft + panels * (kPanelW + kGap);
  const double height = kTop + kPanelH + kBottom;
  std::string svg = Header(width, height, title);
  const double lo = e.comms.empty() ? 0 : e.comms.front();
  const double hi = e.comms.empty() ? 1 : e.comms.back();
  for (size_t p = 0; p < e.sizes.size(); ++p) {
    const Frame f{kLeft + static_cast<double>(p) * (kPanelW + kGap), kTop, lo,
                  hi, e.y_max};
    Axes(f, e.sizes[p], e.comms, svg);
    for (const std::string& system : e.systems) {
      std::vector<const EfficiencyCell*> series;
      for (const EfficiencyCell& c : cells) {
        if (c.system == system && c.vehicles == e.sizes[p])
          series.push_back(&c);
      }
      if (!series.empty()) Series(f, series, svg);
    }
  }
  Legend(e.systems, note, height - 22, svg);
  return svg + "</svg>\n";
}

}  // namespace biimaps::executor::sim
