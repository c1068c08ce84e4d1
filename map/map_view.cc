// SPDX-License-Identifier: Apache-2.0
#include "map/map_view.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "compiler/geodesy.h"
#include "compiler/xml_escape.h"
#include "map/graticule.h"
#include "render/marks.h"

namespace biimaps::map {
namespace {

constexpr double kMapPx = 720;   // the map's longer side
constexpr double kMargin = 20;   // around the map
constexpr double kTitlePx = 36;  // the title line above it
constexpr double kNotePx = 18;   // one note line under it
constexpr double kMinPageWidthPx = 560;

// The styles of every class map/ writes; docs/render.md, "The map view",
// describes them in words. Colours are render/'s (render/dot_style.h).
constexpr std::string_view kStyle = R"(<style>
text { font-family: DejaVu Sans, Helvetica, sans-serif; font-size: 12px; fill: #2c3e50; }
.title { font-size: 15px; font-weight: bold; }
.note { font-size: 11px; fill: #5d6d7e; }
.survey-area { fill: #eaf1fb; stroke: #1f618d; stroke-width: 1; stroke-dasharray: 6 3; }
.track { fill: none; stroke: #1f618d; stroke-width: 2; }
.start { fill: #1f618d; }
.tolerance { fill: none; stroke: #5d6d7e; stroke-width: 1; stroke-dasharray: 3 2; }
.waypoint { fill: #2c3e50; }
.loiter { fill: none; stroke: #7d3c98; stroke-width: 2; }
.inspect { fill: #ba4a00; }
.launch { fill: #ffffff; stroke: #2c3e50; stroke-width: 1.5; }
.error .track, .error .loiter, .error .tolerance { stroke: #c0392b; }
.error .waypoint, .error .inspect, .error .start { fill: #c0392b; }
.warning .track, .warning .loiter, .warning .tolerance { stroke: #b9770e; }
.warning .waypoint, .warning .inspect, .warning .start { fill: #b9770e; }
.label { font-size: 11px; }
.label.error { fill: #c0392b; font-weight: bold; }
.label.warning { fill: #b9770e; font-weight: bold; }
.scale, .north { stroke: #2c3e50; stroke-width: 1.5; fill: #2c3e50; }
.frame { fill: #ffffff; stroke: #95a5a6; stroke-width: 1; }
</style>
)";

std::string_view KindClass(OpKind kind) { return OpKindName(kind); }

const std::vector<render::Mark>* MarksOf(const render::Marks* marks,
                                         GoalIndex g) {
  if (marks == nullptr) return nullptr;
  auto it = marks->goals.find(g);
  return it == marks->goals.end() ? nullptr : &it->second;
}

// " error" or " warning" for a goal with findings, else "".
std::string SeverityClass(const render::Marks* marks, GoalIndex g) {
  const std::vector<render::Mark>* found = MarksOf(marks, g);
  if (found == nullptr || found->empty()) return "";
  return render::WorstSeverity(*found) == Severity::kError ? " error"
                                                           : " warning";
}

std::string Tooltip(const Plan& plan, const render::Marks* marks, GoalIndex g) {
  std::string text = plan.goals[g].name;
  if (const auto* found = MarksOf(marks, g)) {
    for (const render::Mark& m : *found) {
      text += fmt::format("\n{}: {}", CodeName(m.code), m.message);
    }
  }
  return fmt::format("<title>{}</title>", EscapeXml(text));
}

std::string WaypointShapes(const Projection& p, const GoalFeature& f) {
  const Vec3& at = f.track.front();
  std::string out;
  if (f.tolerance) {
    out += fmt::format(
        "<rect class=\"tolerance\" x=\"{}\" y=\"{}\" width=\"{}\" "
        "height=\"{}\"/>",
        Num(p.X(at.x - f.tolerance->x)), Num(p.Y(at.y + f.tolerance->y)),
        Num(p.Length(2 * f.tolerance->x)), Num(p.Length(2 * f.tolerance->y)));
  }
  return out + fmt::format(
                   "<circle class=\"waypoint\" cx=\"{}\" cy=\"{}\" "
                   "r=\"3.5\"/>",
                   Num(p.X(at.x)), Num(p.Y(at.y)));
}

// The symbols of one goal's operation. A feature's kind is one of the
// four map/plan_geometry.cc's FeatureOf admits (its switch names every
// kind), so a kind that is none of the other three is a waypoint.
std::string FeatureShapes(const Projection& p, const GoalFeature& f) {
  const Vec3& at = f.track.front();
  const double x = p.X(at.x), y = p.Y(at.y);
  if (f.kind == OpKind::kLawnmower) {
    return fmt::format(
        "<polyline class=\"track\" points=\"{}\"/><circle class=\"start\" "
        "cx=\"{}\" cy=\"{}\" r=\"3.5\"/>",
        Points(p, f.track), Num(x), Num(y));
  }
  if (f.kind == OpKind::kLoiter) {
    return fmt::format(
        "<circle class=\"loiter\" cx=\"{0}\" cy=\"{1}\" r=\"{2}\"/><circle "
        "class=\"waypoint\" cx=\"{0}\" cy=\"{1}\" r=\"2\"/>",
        Num(x), Num(y), Num(std::max(p.Length(f.radius), 3.0)));
  }
  if (f.kind == OpKind::kInspect) {
    return fmt::format(R"(<path class="inspect" d="M{} {}l5 5l-5 5l-5 -5z"/>)",
                       Num(x), Num(y - 5));
  }
  return WaypointShapes(p, f);
}

std::string GoalShapes(const Plan& plan, const PlanGeometry& geometry,
                       const render::Marks* marks, const Projection& p) {
  std::string out;
  for (const GoalFeature& f : geometry.goals) {
    out += fmt::format(
        "<g id=\"goal-{}\" class=\"goal {}{}\" data-goal=\"{}\">{}{}</g>\n",
        f.goal, KindClass(f.kind), SeverityClass(marks, f.goal),
        EscapeXml(plan.goals[f.goal].name), Tooltip(plan, marks, f.goal),
        FeatureShapes(p, f));
  }
  return out;
}

std::string SurveyShapes(const PlanGeometry& geometry, const Projection& p) {
  if (!geometry.survey) return "";
  const executor::sim::Area& a = *geometry.survey;
  return fmt::format(
      "<rect class=\"survey-area\" x=\"{}\" y=\"{}\" width=\"{}\" "
      "height=\"{}\"><title>survey area</title></rect>\n",
      Num(p.X(a.x0)), Num(p.Y(a.y1)), Num(p.Length(a.x1 - a.x0)),
      Num(p.Length(a.y1 - a.y0)));
}

// Each sidescan line widened by its range: where a contact, and so an
// instance of the target template, can come from. Round caps and joins
// give the band around a line; the group's opacity keeps overlaps even.
std::string TemplateShapes(const PlanGeometry& geometry, const Projection& p) {
  std::string out;
  for (const executor::sim::Segment& s : geometry.swaths) {
    out += fmt::format(
        "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#1e8449\" "
        "stroke-width=\"{}\" stroke-linecap=\"round\"/>\n",
        Num(p.X(s.a.x)), Num(p.Y(s.a.y)), Num(p.X(s.b.x)), Num(p.Y(s.b.y)),
        Num(p.Length(2 * s.range)));
  }
  return out;
}

std::string LaunchShapes(const Plan& plan, const Projection& p) {
  std::string out;
  for (const Vehicle& vehicle : plan.fleet) {
    const Vec3& at = vehicle.start;
    const double x = p.X(at.x), y = p.Y(at.y);
    out += fmt::format(
        "<g class=\"launch-point\" data-vehicle=\"{}\"><title>{} launch</title>"
        "<path class=\"launch\" d=\"M{} {}l5 9h-10z\"/></g>\n",
        EscapeXml(vehicle.name), EscapeXml(vehicle.name), Num(x), Num(y - 6));
    // Left of the triangle: goal labels go to the right of their points.
    out +=
        Text(x - 7, y + 4, vehicle.name, R"(class="label" text-anchor="end")");
  }
  return out;
}

std::string NiceLength(double metres) {
  return metres >= 1000 ? fmt::format("{} km", metres / 1000)
                        : fmt::format("{} m", metres);
}

// A bar about a fifth of the map's longer side (at most 0.6 of its
// width), 1, 2 or 5 times a power of ten.
std::string ScaleBar(const Projection& p) {
  const Box world = p.world();
  const double target = std::min(std::max(world.width(), world.height()) / 5,
                                 world.width() * 0.6);
  double length = std::pow(10.0, std::floor(std::log10(target)));
  for (double step : {2.0, 5.0}) {
    if (length * step <= target) length = std::floor(length * step);
  }
  length = std::max(length, 1.0);
  const double x = p.left() + 12, y = p.top() + p.height_px() - 14;
  const double w = p.Length(length);
  return fmt::format(
             "<g id=\"scale-bar\" class=\"scale\"><path d=\"M{0} "
             "{1}v6h{2}v-6\" "
             "fill=\"none\"/></g>\n",
             Num(x), Num(y - 6), Num(w)) +
         Text(x + w + 6, y + 1, NiceLength(length), "class=\"note\"");
}

std::string NorthArrow(const Projection& p) {
  const double x = p.left() + p.width_px() - 22, y = p.top() + 14;
  return fmt::format(
             "<g id=\"north-arrow\" class=\"north\"><path d=\"M{} {}l7 22l-7 "
             "-6l-7 6z\"/></g>\n",
             Num(x), Num(y)) +
         Text(x - 4, y + 36, "N", "class=\"title\"");
}

}  // namespace

Projection FitProjection(const Box& bounds) {
  return {bounds, kMapPx, kMargin, kTitlePx};
}

std::vector<MapLayer> PlanLayers(const Plan& plan, const PlanGeometry& geometry,
                                 const render::Marks* marks) {
  std::vector<MapLayer> layers;
  layers.push_back({"survey-area", [&geometry](const Projection& p) {
                      return SurveyShapes(geometry, p);
                    }});
  layers.push_back({"template-area", [&geometry](const Projection& p) {
                      const std::string lines = TemplateShapes(geometry, p);
                      return lines.empty()
                                 ? lines
                                 : "<g opacity=\"0.15\">\n" + lines + "</g>\n";
                    }});
  layers.push_back({"goals", [&plan, &geometry, marks](const Projection& p) {
                      return GoalShapes(plan, geometry, marks, p);
                    }});
  layers.push_back({"launches", [&plan](const Projection& p) {
                      return LaunchShapes(plan, p);
                    }});
  return layers;
}

MapLayer LabelLayer(const Plan& plan, const PlanGeometry& geometry,
                    const render::Marks* marks) {
  return {"labels", [&plan, &geometry, marks](const Projection& p) {
            std::string out;
            for (const GoalFeature& f : geometry.goals) {
              std::string text = plan.goals[f.goal].name;
              if (const auto* found = MarksOf(marks, f.goal)) {
                for (const render::Mark& m : *found) {
                  text += " [" + CodeName(m.code) + "]";
                }
              }
              const Vec3& at = f.track.front();
              // Near the right edge a label runs leftwards, inside the map.
              const bool left = p.X(at.x) > p.left() + p.width_px() * 0.75;
              out += Text(p.X(at.x) + (left ? -6 : 6), p.Y(at.y) - 6, text,
                          "class=\"label" + SeverityClass(marks, f.goal) +
                              (left ? R"(" text-anchor="end")" : "\""));
            }
            return out;
          }};
}

std::string ComposeSvg(const Projection& p, const MapPage& page) {
  // Wide enough for the notes under a narrow map.
  const double width = std::max(p.width_px() + 2 * kMargin, kMinPageWidthPx);
  const double notes_top = p.top() + p.height_px() + kNotePx + 4;
  const double height =
      notes_top + kNotePx * static_cast<double>(page.notes.size());
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" "
      "height=\"{1}\" viewBox=\"0 0 {0} {1}\">\n",
      Num(width), Num(height));
  out += std::string(kStyle) + page.head;
  out += fmt::format(
      "<rect width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n<rect "
      "class=\"frame\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/>\n",
      Num(width), Num(height), Num(p.left()), Num(p.top()), Num(p.width_px()),
      Num(p.height_px()));
  out += Text(kMargin, 24, page.title, "class=\"title\"");
  for (const MapLayer& layer : page.layers) {
    out +=
        "<g id=\"" + EscapeXml(layer.id) + "\">\n" + layer.draw(p) + "</g>\n";
  }
  out += ScaleBar(p) + NorthArrow(p);
  for (size_t i = 0; i < page.notes.size(); ++i) {
    out += Text(kMargin, notes_top + kNotePx * static_cast<double>(i),
                page.notes[i], "class=\"note\"");
  }
  return out + "</svg>\n";
}

namespace {

// What --lint found that the map cannot place on a goal's symbol.
std::vector<std::string> FindingNotes(const Plan& plan,
                                      const PlanGeometry& geometry,
                                      const render::Marks& marks) {
  std::vector<std::string> notes;
  size_t errors = 0, warnings = 0;
  auto count = [&](const render::Mark& m) {
    ++(m.severity == Severity::kError ? errors : warnings);
  };
  for (const render::Mark& m : marks.plan) {
    count(m);
    notes.push_back(CodeName(m.code) + " (plan): " + m.message);
  }
  for (const auto& [g, found] : marks.goals) {
    const bool placed =
        std::any_of(geometry.goals.begin(), geometry.goals.end(),
                    [g = g](const GoalFeature& f) { return f.goal == g; });
    for (const render::Mark& m : found) {
      count(m);
      if (!placed) {
        notes.push_back(CodeName(m.code) + " (" + plan.goals[g].name +
                        "): " + m.message);
      }
    }
  }
  notes.insert(notes.begin(), fmt::format("lint: {} error{}, {} warning{}",
                                          errors, errors == 1 ? "" : "s",
                                          warnings, warnings == 1 ? "" : "s"));
  return notes;
}

}  // namespace

std::string WriteMapSvg(const Plan& plan, const MapOptions& options) {
  const PlanGeometry geometry = GeometryOf(plan, options.executable);
  const render::Marks* marks = options.marks ? &*options.marks : nullptr;
  MapPage page;
  page.title = plan.name.empty() ? "plan map" : plan.name;
  page.layers = PlanLayers(plan, geometry, marks);
  if (const std::optional<GeoOrigin>& o = plan.geo_origin) {
    // Under everything else: the chart's grid.
    page.layers.insert(page.layers.begin(),
                       GraticuleLayer(GeoFrame(o->lat, o->lon, o->height)));
  }
  for (const MapLayer& overlay : options.overlays)
    page.layers.push_back(overlay);
  page.layers.push_back(LabelLayer(plan, geometry, marks));
  page.notes.emplace_back(
      plan.geo_origin
          ? "plan metres from the <geo-origin>, x east, y north, with the "
            "WGS84 lat/lon grid; tracks as the executor flies them"
          : "plan metres: x east, y north; tracks as the executor flies "
            "them");
  if (marks) {
    for (std::string& note : FindingNotes(plan, geometry, *marks)) {
      page.notes.push_back(std::move(note));
    }
  }
  return ComposeSvg(FitProjection(geometry.bounds), page);
}

}  // namespace biimaps::map
