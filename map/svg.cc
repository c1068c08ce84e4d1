// SPDX-License-Identifier: Apache-2.0
#include "map/svg.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "compiler/xml_escape.h"

namespace biimaps::map {

std::string Num(double value) {
  // A NaN or infinity never reaches here from a plan the front end
  // accepted; print it as zero rather than as text no viewer reads.
  if (!std::isfinite(value) || std::abs(value) < 0.005) return "0.00";
  return fmt::format("{:.2f}", value);
}

void Box::Add(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  if (empty) {
    x0 = x1 = x;
    y0 = y1 = y;
    empty = false;
    return;
  }
  x0 = std::min(x0, x);
  x1 = std::max(x1, x);
  y0 = std::min(y0, y);
  y1 = std::max(y1, y);
}

void Box::Add(const Box& other) {
  if (other.empty) return;
  Add(other.x0, other.y0);
  Add(other.x1, other.y1);
}

Projection::Projection(Box world, double max_px, double left, double top)
    : left_(left), top_(top) {
  if (world.empty) world.Add(0, 0);
  // A single point or a line still gets a map of some size around it.
  constexpr double kMinSide = 20;
  const double grow_x = std::max(0.0, kMinSide - world.width()) / 2;
  const double grow_y = std::max(0.0, kMinSide - world.height()) / 2;
  world.x0 -= grow_x;
  world.x1 += grow_x;
  world.y0 -= grow_y;
  world.y1 += grow_y;
  const double pad = std::max(world.width(), world.height()) / 10;
  x0_ = world.x0 - pad;
  y1_ = world.y1 + pad;
  const double w = world.width() + 2 * pad;
  const double h = world.height() + 2 * pad;
  scale_ = max_px / std::max(w, h);
  width_px_ = w * scale_;
  height_px_ = h * scale_;
}

Box Projection::world() const {
  Box box;
  box.Add(x0_, y1_ - height_px_ / scale_);
  box.Add(x0_ + width_px_ / scale_, y1_);
  return box;
}

std::string Points(const Projection& p, std::span<const Vec3> points) {
  std::string out;
  for (const Vec3& v : points) {
    if (!out.empty()) out += ' ';
    out += Num(p.X(v.x));
    out += ',';
    out += Num(p.Y(v.y));
  }
  return out;
}

std::string Text(double x, double y, std::string_view text,
                 std::string_view attributes) {
  return fmt::format("<text x=\"{}\" y=\"{}\" {}>{}</text>\n", Num(x), Num(y),
                     attributes, EscapeXml(text));
}

}  // namespace biimaps::map
