// SPDX-License-Identifier: Apache-2.0
// The plan builder's part for points on the chart: <geo-origin>, and x/y
// or lat/lon on every point (docs/plan-language.md, "Coordinates on the
// chart"). A lat/lon point is converted to local metres here, as soon as it
// is read, so that a ref to a coordinate definition copies the metres like
// any other; the schema puts <geo-origin> before everything that can hold
// a point.
#include <fmt/format.h>

#include <cmath>

#include "compiler/attribute_values.h"
#include "compiler/geodesy.h"
#include "compiler/plan_builder_impl.h"

namespace biimaps {

void PlanBuilder::Impl::StartGeoOrigin(const Attributes& attrs,
                                       const ElementSite& site) {
  GeoOrigin origin;
  origin.loc = site.loc();
  GeoPoint at;
  bool valid = ReadLatLon("geo-origin", attrs, site, at);
  origin.lat = at.lat;
  origin.lon = at.lon;
  origin.height = attrs.Double("height").value_or(0);
  if (!std::isfinite(origin.height)) {
    Later<Code::kGeoOutOfRange>(
        site.AttributeLoc("height"),
        fmt::format("height '{}' of 'geo-origin' is not a finite number",
                    Trim(attrs.Get("height").value_or(""))));
    valid = false;
  }
  // Kept even when invalid, so that the plan's lat/lon points are not also
  // called origin-less (BIM111): the one finding is the origin's.
  plan_.geo_origin = origin;
  if (valid) geo_frame_.emplace(origin.lat, origin.lon, origin.height);
}

bool PlanBuilder::Impl::ReadLatLon(std::string_view element,
                                   const Attributes& attrs,
                                   const ElementSite& site, GeoPoint& out) {
  bool valid = true;
  for (bool latitude : {true, false}) {
    const char* name = latitude ? "lat" : "lon";
    std::string_view text = Trim(attrs.Get(name).value_or(""));
    double value = ParseDouble(text).value_or(NAN);
    (latitude ? out.lat : out.lon) = value;
    if (latitude ? ValidLatitude(value) : ValidLongitude(value)) continue;
    Later<Code::kGeoOutOfRange>(
        site.AttributeLoc(name),
        fmt::format("{} '{}' of '{}' is outside {} (decimal degrees, WGS84)",
                    latitude ? "latitude" : "longitude", text, element,
                    latitude ? "-90..90" : "-180..180"));
    valid = false;
  }
  return valid;
}

void PlanBuilder::Impl::ReadPoint(std::string_view element,
                                  const Attributes& attrs,
                                  const ElementSite& site, bool tolerance,
                                  Vec3& out, HeapOptional<GeoPoint>& geo) {
  out = {attrs.Double("x").value_or(0), attrs.Double("y").value_or(0),
         attrs.Double("z").value_or(0)};
  const bool has_lat = attrs.Get("lat").has_value();
  const bool has_lon = attrs.Get("lon").has_value();
  if (!has_lat && !has_lon) return CheckRadius(element, out, site);
  const SourceLoc at = site.AttributeLoc(has_lat ? "lat" : "lon");
  if (tolerance) {
    return Later<Code::kMixedCoordinateForms>(
        at,
        "a tolerance is an extent in metres: give it as x/y/z, not "
        "lat/lon");
  }
  if (attrs.Get("x") || attrs.Get("y")) {
    return Later<Code::kMixedCoordinateForms>(
        at, fmt::format("'{}' has both x/y and lat/lon", element));
  }
  if (has_lat != has_lon) {
    return Later<Code::kMixedCoordinateForms>(
        at, fmt::format("'{}' has {} without {}", element,
                        has_lat ? "lat" : "lon", has_lat ? "lon" : "lat"));
  }
  GeoPoint p;
  if (!ReadLatLon(element, attrs, site, p)) return;
  if (!plan_.geo_origin) {
    return Later<Code::kGeoWithoutOrigin>(at, element);
  }
  geo = p;
  if (!geo_frame_) return;  // the origin's own finding stands for it
  LocalPoint local = geo_frame_->ToLocal(p.lat, p.lon);
  out.x = local.x;
  out.y = local.y;
  CheckRadius(element, out, site);
}

void PlanBuilder::Impl::CheckRadius(std::string_view element, const Vec3& at,
                                    const ElementSite& site) {
  if (!geo_frame_) return;
  const double distance = std::hypot(at.x, at.y);
  // A non-finite x or y has its own finding (BIM502).
  if (std::isfinite(distance) && distance > kMaxGeoRadiusMetres) {
    Later<Code::kTooFarFromOrigin>(site.loc(), element, distance,
                                   kMaxGeoRadiusMetres);
  }
}

}  // namespace biimaps
