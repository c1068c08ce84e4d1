// SPDX-License-Identifier: Apache-2.0
#include "compiler/geodesy.h"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>

namespace biimaps {

bool ValidLatitude(double lat) {
  return std::isfinite(lat) && lat >= -90 && lat <= 90;
}
bool ValidLongitude(double lon) {
  return std::isfinite(lon) && lon >= -180 && lon <= 180;
}

struct GeoFrame::Impl {
  Impl(double lat, double lon, double h)
      : frame(lat, lon, h, GeographicLib::Geocentric::WGS84()), height(h) {}
  GeographicLib::LocalCartesian frame;
  double height;
};

GeoFrame::GeoFrame(double lat, double lon, double height)
    : impl_(std::make_shared<const Impl>(lat, lon, height)) {}

LocalPoint GeoFrame::ToLocal(double lat, double lon) const {
  double x = 0;
  double y = 0;
  double up = 0;
  impl_->frame.Forward(lat, lon, impl_->height, x, y, up);
  return {x, y};
}

GeoPoint GeoFrame::ToGeo(double x, double y) const {
  // A datum point lies below the tangent plane (by about d^2 / 2R), so the
  // up component that goes with x, y is not known in advance: start on the
  // plane and move down by the height error. The error shrinks by a factor
  // of about (d / R)^2 a step; three steps leave nanometres at 50 km.
  double up = 0;
  double lat = 0;
  double lon = 0;
  double h = 0;
  for (int step = 0; step < 4; ++step) {
    impl_->frame.Reverse(x, y, up, lat, lon, h);
    up -= h - impl_->height;
  }
  impl_->frame.Reverse(x, y, up, lat, lon, h);
  return {lat, lon};
}

}  // namespace biimaps
