// SPDX-License-Identifier: Apache-2.0
// The lat/lon grid of the map view, for a plan with a <geo-origin>
// (docs/render.md, "The map view"): parallels and meridians at a round
// step, drawn through the plan's own conversion (compiler/geodesy.h), so
// the grid is exactly where the plan's lat/lon points are.
#ifndef BIIMAPS_MAP_GRATICULE_H_
#define BIIMAPS_MAP_GRATICULE_H_

#include <string>

#include "compiler/geodesy.h"
#include "map/map_view.h"

namespace biimaps::map {

// The step between grid lines, in degrees, for a span of `span_degrees`:
// the smallest of 1°, 30', 15', 10', 5', 2', 1', 30", 15", 10", 5", 2", 1"
// that gives at most five lines across it.
[[nodiscard]] double GraticuleStep(double span_degrees);

// "56°23'N", "4°12'30"W": a grid line's label, to the second where the
// step needs it.
[[nodiscard]] std::string GraticuleLabel(double degrees, bool latitude);

// Layer "graticule": the grid over the projection's view, clipped to its
// frame, each line labelled at the left (parallels) or bottom (meridians).
[[nodiscard]] MapLayer GraticuleLayer(const GeoFrame& frame);

}  // namespace biimaps::map

#endif  // BIIMAPS_MAP_GRATICULE_H_
