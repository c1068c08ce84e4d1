// SPDX-License-Identifier: Apache-2.0
// GIS exports (docs/cli.md, "biimaps export"): a plan's geometry, and a
// simulated run's vehicle tracks, as RFC 7946 GeoJSON or KML 2.2 in WGS84,
// through the plan's <geo-origin> (compiler/geodesy.h).
//
// On top of compiler/ and executor/: a lawnmower's track is the one the
// executor's cost model flies (executor::PathOf), and tracks come from the
// simulator's RunResult. The output is deterministic: features in plan
// order, degrees with 7 decimals (about 1 cm), metres and seconds with 2
// and 1.
#ifndef BIIMAPS_GIS_GEO_EXPORT_H_
#define BIIMAPS_GIS_GEO_EXPORT_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/geodesy.h"
#include "compiler/plan.h"
#include "compiler/status.h"
#include "executor/sim/simulation.h"

namespace biimaps::gis {

enum class GisFormat { kGeoJson, kKml };

// "geojson", "kml"; nullopt for anything else.
[[nodiscard]] std::optional<GisFormat> ParseGisFormat(std::string_view name);

// A loiter circle is drawn as a polygon of this many segments.
inline constexpr int kCircleSegments = 64;

// The frame to export `plan` in: its <geo-origin>, or `origin` (lat, lon on
// the ellipsoid, height 0) for a plan without one. kInvalidArgument, its
// message saying why, when the plan has no origin and none is given, when
// both are (the plan's lat/lon were written against its own), or when
// `origin` is out of range.
StatusOr<GeoFrame> ExportFrame(const Plan& plan,
                               const std::optional<GeoPoint>& origin);

// "LAT,LON" in decimal degrees (the --origin option); nullopt when it is
// not two numbers separated by a comma.
[[nodiscard]] std::optional<GeoPoint> ParseLatLon(std::string_view text);

// The plan's geometry: vehicle starts, waypoints, lawnmower tracks and
// their areas, loiter centres and circles, inspection points, the survey
// area and the target template's area (docs/cli.md lists the features and
// their properties). Goals inside the target template have no fixed
// position and give no feature of their own.
[[nodiscard]] std::string ExportPlanGeometry(const Plan& plan,
                                             const GeoFrame& frame,
                                             GisFormat format);

// One LineString per vehicle of `run` (RunResult::tracks), with its times
// (seconds) and depths (metres) per vertex as the properties "times" and
// "depths". REQUIRES: run.tracks is not empty.
[[nodiscard]] std::string ExportTracks(const Plan& plan,
                                       const executor::sim::RunResult& run,
                                       const GeoFrame& frame);

}  // namespace biimaps::gis

#endif  // BIIMAPS_GIS_GEO_EXPORT_H_
