// SPDX-License-Identifier: Apache-2.0
// Geodesy for georeferenced plans (docs/plan-language.md, "Coordinates on
// the chart"): the plan's local frame in metres (x east, y north, z depth
// below the depth datum) tied to WGS84 at the plan's <geo-origin>.
//
// The frame is GeographicLib's LocalCartesian (east-north-up tangent plane)
// at the origin's latitude, longitude and height. A point given as lat/lon
// is taken on the depth datum (the origin's height); its x, y are the east
// and north components of that geodetic point in the tangent frame. z is
// never converted: it is depth below the datum, what a vehicle's pressure
// sensor measures, not distance below the tangent plane.
//
// GeographicLib stays behind this interface (the header does not include
// it), so only biimaps_compiler links it.
#ifndef BIIMAPS_COMPILER_GEODESY_H_
#define BIIMAPS_COMPILER_GEODESY_H_

#include <memory>

namespace biimaps {

// Latitude, longitude in decimal degrees (WGS84).
struct GeoPoint {
  double lat = 0;
  double lon = 0;
  friend bool operator==(const GeoPoint&, const GeoPoint&) = default;
};

// The east, north offsets in metres of a point in the local frame.
struct LocalPoint {
  double x = 0;
  double y = 0;
};

// Valid WGS84 coordinates: finite, latitude in [-90, 90], longitude in
// [-180, 180].
[[nodiscard]] bool ValidLatitude(double lat);
[[nodiscard]] bool ValidLongitude(double lon);

// How far from the origin (horizontally, in metres of the local frame) a
// plan's points may lie when the plan has an origin: beyond it the tangent
// plane's distances differ from the ellipsoid's by more than half a metre
// (BIM114).
inline constexpr double kMaxGeoRadiusMetres = 50'000;

// The local frame of one origin. Cheap to copy (the GeographicLib object is
// shared, immutable).
class GeoFrame {
 public:
  // REQUIRES: ValidLatitude(lat), ValidLongitude(lon), height finite.
  GeoFrame(double lat, double lon, double height);

  // The local x (east), y (north) of the point at lat, lon on the datum.
  // REQUIRES: valid lat, lon.
  [[nodiscard]] LocalPoint ToLocal(double lat, double lon) const;
  // The inverse of ToLocal: the lat, lon (longitude in [-180, 180)) of the
  // datum point whose local x, y are these; exact to well under a
  // millimetre within kMaxGeoRadiusMetres.
  [[nodiscard]] GeoPoint ToGeo(double x, double y) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_GEODESY_H_
