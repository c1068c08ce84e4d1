// SPDX-License-Identifier: Apache-2.0
#include "gis/geo_export.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <utility>

#include "compiler/xml_escape.h"
#include "executor/cost_model.h"

namespace biimaps::gis {
namespace {

// One exported feature, in local metres until it is written.
struct Feature {
  enum class Kind { kPoint, kLine, kPolygon };
  Kind kind = Kind::kPoint;
  std::vector<Vec3> points;  // a polygon's ring, not closed
  std::vector<std::pair<std::string, std::string>> strings;
  std::vector<std::pair<std::string, double>> numbers;
};

Feature Make(Feature::Kind kind, std::string what, const std::string& name,
             std::vector<Vec3> points) {
  Feature f;
  f.kind = kind;
  f.points = std::move(points);
  f.strings = {{"kind", std::move(what)}, {"name", name}};
  return f;
}

double Cross(const Vec3& o, const Vec3& a, const Vec3& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// The convex hull, counter-clockwise (RFC 7946's exterior ring order), by
// Andrew's monotone chain; fewer than 3 points when they are collinear.
std::vector<Vec3> Hull(std::vector<Vec3> p) {
  std::sort(p.begin(), p.end(), [](const Vec3& a, const Vec3& b) {
    return a.x != b.x ? a.x < b.x : a.y < b.y;
  });
  if (p.size() < 3) return {};
  std::vector<Vec3> h(2 * p.size());
  size_t k = 0;
  for (const Vec3& q : p) {
    while (k >= 2 && Cross(h[k - 2], h[k - 1], q) <= 0) --k;
    h[k++] = q;
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  if (h.size() < 3) h.clear();
  return h;
}

std::vector<Vec3> Circle(const Vec3& c, double r) {
  std::vector<Vec3> ring;
  for (int i = 0; i < kCircleSegments; ++i) {
    const double a = 2 * std::numbers::pi * i / kCircleSegments;
    ring.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a), c.z});
  }
  return ring;
}

// The features of one static goal's operation (none without a fixed place).
void GoalFeatures(const Plan& plan, GoalIndex g, std::vector<Feature>& out,
                  std::vector<Vec3>& survey) {
  const Goal& goal = plan.goals[g];
  const Operation& op = *goal.operation;
  if (!op.position || op.position->target) return;
  const Vec3& at = op.position->value;
  const size_t first = out.size();
  switch (op.kind) {
    case OpKind::kWaypoint:
      out.push_back(Make(Feature::Kind::kPoint, "waypoint", goal.name, {at}));
      break;
    case OpKind::kLawnmower: {
      auto track = executor::PathOf(op, nullptr, at).track;
      survey.insert(survey.end(), track.begin(), track.end());
      if (track.size() >= 2) {
        out.push_back(
            Make(Feature::Kind::kLine, "lawnmower-track", goal.name, track));
      }
      if (auto area = Hull(track); !area.empty()) {
        out.push_back(
            Make(Feature::Kind::kPolygon, "lawnmower-area", goal.name, area));
      }
      break;
    }
    case OpKind::kLoiter:
      out.push_back(Make(Feature::Kind::kPoint, "loiter", goal.name, {at}));
      if (op.radius && std::isfinite(*op.radius) && *op.radius > 0) {
        out.push_back(Make(Feature::Kind::kPolygon, "loiter-circle", goal.name,
                           Circle(at, *op.radius)));
        out.back().numbers.emplace_back("radius_m", *op.radius);
      }
      break;
    case OpKind::kInspect:
      out.push_back(Make(Feature::Kind::kPoint, "inspect", goal.name, {at}));
      break;
    default:
      break;
  }
  for (size_t i = first; i < out.size(); ++i)
    out[i].numbers.insert(out[i].numbers.begin(), {"goal_id", goal.id});
}

// The survey area (hull of every lawnmower track) and, with a target
// template, the template's area: where sidescan can report a target, the
// survey's bounding box grown by the widest sidescan range.
void AreaFeatures(const Plan& plan, const std::vector<Vec3>& survey,
                  std::vector<Feature>& out) {
  std::vector<Vec3> hull = Hull(survey);
  if (hull.empty()) return;
  out.push_back(Make(Feature::Kind::kPolygon, "survey-area", plan.name, hull));
  if (!plan.targets || plan.targets->root >= plan.goals.size()) return;
  double range = 0;
  for (GoalIndex g = 0; g < plan.static_goal_count; ++g) {
    const auto& op = plan.goals[g].operation;
    if (op && op->kind == OpKind::kSidescan && op->extra().range &&
        std::isfinite(*op->extra().range))
      range = std::max(range, *op->extra().range);
  }
  double x0 = hull[0].x;
  double x1 = x0;
  double y0 = hull[0].y;
  double y1 = y0;
  for (const Vec3& p : hull) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  x0 -= range;
  x1 += range;
  y0 -= range;
  y1 += range;
  out.push_back(Make(Feature::Kind::kPolygon, "target-area",
                     plan.goals[plan.targets->root].name,
                     {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}}));
  out.back().numbers.emplace_back("sidescan_range_m", range);
}

std::vector<Feature> PlanFeatures(const Plan& plan) {
  std::vector<Feature> out;
  for (const Vehicle& v : plan.fleet) {
    out.push_back(
        Make(Feature::Kind::kPoint, "vehicle-start", v.name, {v.start}));
    out.back().numbers.emplace_back("vehicle_id", v.id);
  }
  std::vector<Vec3> survey;
  for (GoalIndex g = 0; g < plan.static_goal_count; ++g) {
    if (plan.goals[g].operation) GoalFeatures(plan, g, out, survey);
  }
  AreaFeatures(plan, survey, out);
  return out;
}

std::string Number(double v, int decimals) {
  std::string s = fmt::format("{:.{}f}", v, decimals);
  // One spelling of zero: "-0.00" would make equal values differ in bytes.
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-')
    s.erase(0, 1);
  return s;
}

// A property value: ids and counts as integers, measures with 2 decimals.
std::string Property(double v) {
  return v == std::trunc(v) && std::fabs(v) < 1e15 ? Number(v, 0)
                                                   : Number(v, 2);
}

std::string Json(const std::string& s) { return nlohmann::json(s).dump(); }

// "lon,lat" pairs, with `sep` between and `open`/`close` around each.
std::string Positions(const std::vector<Vec3>& pts, const GeoFrame& frame,
                      bool close_ring, const char* open, const char* close,
                      const char* sep) {
  std::string out;
  const size_t n = pts.size() + (close_ring ? 1 : 0);
  for (size_t i = 0; i < n; ++i) {
    const Vec3& p = pts[i % pts.size()];
    GeoPoint g = frame.ToGeo(p.x, p.y);
    if (i > 0) out += sep;
    out += fmt::format("{}{},{}{}", open, Number(g.lon, 7), Number(g.lat, 7),
                       close);
  }
  return out;
}

std::string GeoJsonGeometry(const Feature& f, const GeoFrame& frame) {
  switch (f.kind) {
    case Feature::Kind::kPoint:
      return R"({"type":"Point","coordinates":)" +
             Positions(f.points, frame, false, "[", "]", ",") + "}";
    case Feature::Kind::kLine:
      return R"({"type":"LineString","coordinates":[)" +
             Positions(f.points, frame, false, "[", "]", ",") + "]}";
    case Feature::Kind::kPolygon:
      return R"({"type":"Polygon","coordinates":[[)" +
             Positions(f.points, frame, true, "[", "]", ",") + "]]}";
  }
  return {};
}

std::string GeoJson(const Plan& plan, const std::vector<Feature>& features,
                    const GeoFrame& frame) {
  std::string out =
      fmt::format(R"({{"type":"FeatureCollection","name":{},"features":[)",
                  Json(plan.name));
  for (size_t i = 0; i < features.size(); ++i) {
    const Feature& f = features[i];
    out += i == 0 ? "\n" : ",\n";
    out += R"({"type":"Feature","properties":{)";
    const char* comma = "";
    for (const auto& [key, value] : f.strings) {
      out += fmt::format("{}{}:{}", comma, Json(key), Json(value));
      comma = ",";
    }
    for (const auto& [key, value] : f.numbers) {
      out += fmt::format("{}{}:{}", comma, Json(key), Property(value));
    }
    out += "},\"geometry\":" + GeoJsonGeometry(f, frame) + "}";
  }
  return out + "\n]}\n";
}

std::string KmlGeometry(const Feature& f, const GeoFrame& frame) {
  switch (f.kind) {
    case Feature::Kind::kPoint:
      return "<Point><coordinates>" +
             Positions(f.points, frame, false, "", "", " ") +
             "</coordinates></Point>";
    case Feature::Kind::kLine:
      return "<LineString><coordinates>" +
             Positions(f.points, frame, false, "", "", " ") +
             "</coordinates></LineString>";
    case Feature::Kind::kPolygon:
      return "<Polygon><outerBoundaryIs><LinearRing><coordinates>" +
             Positions(f.points, frame, true, "", "", " ") +
             "</coordinates></LinearRing></outerBoundaryIs></Polygon>";
  }
  return {};
}

std::string Kml(const Plan& plan, const std::vector<Feature>& features,
                const GeoFrame& frame) {
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n";
  out += "<name>" + EscapeXml(plan.name) + "</name>\n";
  for (const Feature& f : features) {
    out += "<Placemark><name>" + EscapeXml(f.strings[1].second) +
           "</name><ExtendedData>";
    for (const auto& [key, value] : f.strings) {
      out += fmt::format(R"(<Data name="{}"><value>{}</value></Data>)",
                         EscapeXml(key), EscapeXml(value));
    }
    for (const auto& [key, value] : f.numbers) {
      out += fmt::format(R"(<Data name="{}"><value>{}</value></Data>)",
                         EscapeXml(key), Property(value));
    }
    out += "</ExtendedData>" + KmlGeometry(f, frame) + "</Placemark>\n";
  }
  return out + "</Document>\n</kml>\n";
}

}  // namespace

std::optional<GisFormat> ParseGisFormat(std::string_view name) {
  if (name == "geojson") return GisFormat::kGeoJson;
  if (name == "kml") return GisFormat::kKml;
  return std::nullopt;
}

std::optional<GeoPoint> ParseLatLon(std::string_view text) {
  const size_t comma = text.find(',');
  if (comma == std::string_view::npos) return std::nullopt;
  GeoPoint p;
  for (auto [part, out] : {std::pair{text.substr(0, comma), &p.lat},
                           std::pair{text.substr(comma + 1), &p.lon}}) {
    auto [end, ec] =
        std::from_chars(part.data(), part.data() + part.size(), *out);
    if (ec != std::errc() || end != part.data() + part.size() || part.empty())
      return std::nullopt;
  }
  return p;
}

StatusOr<GeoFrame> ExportFrame(const Plan& plan,
                               const std::optional<GeoPoint>& origin) {
  if (plan.geo_origin && origin) {
    return Status(
        StatusCode::kInvalidArgument,
        fmt::format(
            "plan '{}' has its own <geo-origin>; --origin is for plans without "
            "one",
            plan.name));
  }
  if (plan.geo_origin) {
    const GeoOrigin& o = *plan.geo_origin;
    return GeoFrame(o.lat, o.lon, o.height);
  }
  if (!origin) {
    return Status(
        StatusCode::kInvalidArgument,
        fmt::format("plan '{}' has no <geo-origin> (docs/plan-language.md, "
                    "\"Coordinates "
                    "on the chart\"): add one, or give --origin LAT,LON",
                    plan.name));
  }
  if (!ValidLatitude(origin->lat) || !ValidLongitude(origin->lon)) {
    return Status(StatusCode::kInvalidArgument,
                  "--origin wants a latitude in -90..90 and a longitude in "
                  "-180..180");
  }
  return GeoFrame(origin->lat, origin->lon, 0);
}

std::string ExportPlanGeometry(const Plan& plan, const GeoFrame& frame,
                               GisFormat format) {
  const std::vector<Feature> features = PlanFeatures(plan);
  return format == GisFormat::kKml ? Kml(plan, features, frame)
                                   : GeoJson(plan, features, frame);
}

std::string ExportTracks(const Plan& plan, const executor::sim::RunResult& run,
                         const GeoFrame& frame) {
  std::string out =
      fmt::format(R"({{"type":"FeatureCollection","name":{},"features":[)",
                  Json(plan.name + " tracks"));
  for (size_t v = 0; v < run.tracks.size(); ++v) {
    std::vector<executor::sim::TrackSample> track = run.tracks[v];
    // A LineString needs two positions: a vehicle that never moved has its
    // one sample twice.
    if (track.size() == 1) track.push_back(track[0]);
    std::vector<Vec3> points;
    std::string times;
    std::string depths;
    for (const auto& s : track) {
      points.push_back(s.at);
      times += (times.empty() ? "" : ",") + Number(s.t_s, 1);
      depths += (depths.empty() ? "" : ",") + Number(s.at.z, 2);
    }
    out += v == 0 ? "\n" : ",\n";
    out += fmt::format(
        R"({{"type":"Feature","properties":{{"kind":"track","name":{},)"
        R"("vehicle_id":{},"times":[{}],"depths":[{}]}},"geometry":)"
        R"({{"type":"LineString","coordinates":[{}]}}}})",
        Json(plan.fleet[v].name), plan.fleet[v].id, times, depths,
        Positions(points, frame, false, "[", "]", ","));
  }
  return out + "\n]}\n";
}

}  // namespace biimaps::gis
