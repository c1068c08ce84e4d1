// SPDX-License-Identifier: Apache-2.0
// The SVG that map/ writes, built by hand so its bytes are fixed: numbers
// with two decimals (never "-0.00"), text escaped through compiler/
// xml_escape.h, and a projection from plan metres (x east, y north) to
// pixels (x right, y down) with north up.
#ifndef BIIMAPS_MAP_SVG_H_
#define BIIMAPS_MAP_SVG_H_

#include <span>
#include <string>
#include <string_view>

#include "compiler/plan.h"

namespace biimaps::map {

// `value` with two decimals; values that round to zero are "0.00".
std::string Num(double value);

// An axis-aligned box in plan metres; empty until a point is added.
struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty = true;
  void Add(double x, double y);
  void Add(const Box& other);
  [[nodiscard]] double width() const { return x1 - x0; }
  [[nodiscard]] double height() const { return y1 - y0; }
};

// Plan metres to pixels: `world` (grown to at least 20 m a side and by a
// tenth on every side) fitted into at most max_px by max_px, offset by
// (left, top). North is up.
class Projection {
 public:
  Projection(Box world, double max_px, double left, double top);
  [[nodiscard]] double X(double x) const { return left_ + (x - x0_) * scale_; }
  [[nodiscard]] double Y(double y) const { return top_ + (y1_ - y) * scale_; }
  [[nodiscard]] double Length(double metres) const { return metres * scale_; }
  [[nodiscard]] double scale() const { return scale_; }  // px per metre
  [[nodiscard]] double width_px() const { return width_px_; }
  [[nodiscard]] double height_px() const { return height_px_; }
  [[nodiscard]] double left() const { return left_; }
  [[nodiscard]] double top() const { return top_; }
  // The plan-metre box the map shows.
  [[nodiscard]] Box world() const;

 private:
  double x0_ = 0, y1_ = 0, scale_ = 1;
  double width_px_ = 0, height_px_ = 0, left_ = 0, top_ = 0;
};

// "x,y x,y ..." of `points` projected (a polyline's points attribute).
std::string Points(const Projection& p, std::span<const Vec3> points);

// <text> at (x, y) px with the escaped `text`; `attributes` go in as is.
std::string Text(double x, double y, std::string_view text,
                 std::string_view attributes);

}  // namespace biimaps::map

#endif  // BIIMAPS_MAP_SVG_H_
