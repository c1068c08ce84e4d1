// SPDX-License-Identifier: Apache-2.0
#include "map/graticule.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>
#include <vector>

#include "map/svg.h"

namespace biimaps::map {
namespace {

// Samples along each grid line: over a map of some kilometres the lines
// are all but straight, and this keeps their small curvature.
constexpr int kSamples = 24;
constexpr std::string_view kLabelAttributes =
    R"(class="graticule-label" font-size="10" fill="#7f8c8d")";

// The view's extent in lat/lon: the corners and edge midpoints of the
// world box, converted.
struct GeoBox {
  double lat0 = 90, lat1 = -90, lon0 = 180, lon1 = -180;
};

GeoBox ViewExtent(const GeoFrame& frame, const Box& world) {
  GeoBox out;
  const double xs[] = {world.x0, (world.x0 + world.x1) / 2, world.x1};
  const double ys[] = {world.y0, (world.y0 + world.y1) / 2, world.y1};
  for (double x : xs) {
    for (double y : ys) {
      const GeoPoint g = frame.ToGeo(x, y);
      out.lat0 = std::min(out.lat0, g.lat);
      out.lat1 = std::max(out.lat1, g.lat);
      out.lon0 = std::min(out.lon0, g.lon);
      out.lon1 = std::max(out.lon1, g.lon);
    }
  }
  return out;
}

// The multiples of `step` inside [lo, hi].
std::vector<double> LinesIn(double lo, double hi, double step) {
  std::vector<double> out;
  for (double k = std::ceil(lo / step); k * step <= hi; k += 1) {
    out.push_back(k * step);
  }
  return out;
}

std::string Polyline(const GeoFrame& frame, const Projection& p, bool parallel,
                     double value, double from, double to) {
  std::vector<Vec3> points;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = from + (to - from) * i / kSamples;
    const LocalPoint at =
        parallel ? frame.ToLocal(value, t) : frame.ToLocal(t, value);
    points.push_back(Vec3{at.x, at.y, 0});
  }
  // Styled here, not in the page's style sheet: maps without an origin
  // keep their bytes.
  return "<polyline class=\"graticule\" fill=\"none\" stroke=\"#aab7b8\" "
         "stroke-width=\"0.75\" points=\"" +
         Points(p, points) + "\"/>\n";
}

std::string DrawGrid(const GeoFrame& frame, const Projection& p) {
  const Box world = p.world();
  const GeoBox extent = ViewExtent(frame, world);
  const double step = GraticuleStep(
      std::max(extent.lat1 - extent.lat0, extent.lon1 - extent.lon0));
  std::string out = fmt::format(
      "<clipPath id=\"graticule-clip\"><rect x=\"{}\" y=\"{}\" width=\"{}\" "
      "height=\"{}\"/></clipPath>\n<g clip-path=\"url(#graticule-clip)\">\n",
      Num(p.left()), Num(p.top()), Num(p.width_px()), Num(p.height_px()));
  const double mid_x = (world.x0 + world.x1) / 2;
  const double mid_y = (world.y0 + world.y1) / 2;
  const double left_lon = frame.ToGeo(world.x0, mid_y).lon;
  const double bottom_lat = frame.ToGeo(mid_x, world.y0).lat;
  std::string labels;
  for (double lat : LinesIn(extent.lat0, extent.lat1, step)) {
    out += Polyline(frame, p, true, lat, extent.lon0, extent.lon1);
    const LocalPoint at = frame.ToLocal(lat, left_lon);
    labels += Text(p.left() + 3, p.Y(at.y) - 3, GraticuleLabel(lat, true),
                   kLabelAttributes);
  }
  for (double lon : LinesIn(extent.lon0, extent.lon1, step)) {
    out += Polyline(frame, p, false, lon, extent.lat0, extent.lat1);
    const LocalPoint at = frame.ToLocal(bottom_lat, lon);
    labels += Text(p.X(at.x) + 3, p.top() + p.height_px() - 4,
                   GraticuleLabel(lon, false), kLabelAttributes);
  }
  return out + labels + "</g>\n";
}

}  // namespace

double GraticuleStep(double span_degrees) {
  constexpr std::array<double, 13> kSteps = {
      1.0 / 3600,  2.0 / 3600, 5.0 / 3600, 10.0 / 3600, 15.0 / 3600,
      30.0 / 3600, 1.0 / 60,   2.0 / 60,   5.0 / 60,    10.0 / 60,
      15.0 / 60,   30.0 / 60,  1.0};
  for (double step : kSteps) {
    if (span_degrees / step <= 5) return step;
  }
  return kSteps.back();
}

std::string GraticuleLabel(double degrees, bool latitude) {
  const char hemisphere =
      latitude ? (degrees < 0 ? 'S' : 'N') : (degrees < 0 ? 'W' : 'E');
  // Grid lines sit on whole seconds: round away the conversion's noise.
  const auto total = static_cast<long>(std::lround(std::fabs(degrees) * 3600));
  const long d = total / 3600;
  const long m = total / 60 % 60;
  const long s = total % 60;
  if (s != 0) return fmt::format("{}°{:02}'{:02}\"{}", d, m, s, hemisphere);
  return fmt::format("{}°{:02}'{}", d, m, hemisphere);
}

MapLayer GraticuleLayer(const GeoFrame& frame) {
  return {"graticule",
          [frame](const Projection& p) { return DrawGrid(frame, p); }};
}

}  // namespace biimaps::map
