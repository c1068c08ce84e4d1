// SPDX-License-Identifier: Apache-2.0
// The replay's picture: the plan's map with the run's layers on top; the
// HTML form wraps the same SVG with a slider and a script that shows the
// run up to the slider's time (the URL fragment #t=SECONDS sets the
// time it opens at; the end of the run without one).
#include <fmt/format.h>

#include <array>
#include <cmath>

#include "compiler/xml_escape.h"
#include "map/map_view.h"
#include "map/replay.h"

namespace biimaps::map {
namespace {

// One colour per vehicle, by fleet index (cycled past eight).
constexpr std::array<std::string_view, 8> kVehicleColours = {
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd",
    "#ff7f0e", "#17becf", "#8c564b", "#e377c2"};

std::string_view Colour(uint32_t vehicle) {
  return kVehicleColours[vehicle % kVehicleColours.size()];
}

std::string_view KindName(ReplayEvent::Kind kind) {
  switch (kind) {
    case ReplayEvent::Kind::kMineFound:
      return "mine-found";
    case ReplayEvent::Kind::kTargetDiscovered:
      return "target-discovered";
    case ReplayEvent::Kind::kTargetInspected:
      return "target-inspected";
    case ReplayEvent::Kind::kPrediction:
      return "prediction";
    case ReplayEvent::Kind::kRollback:
      return "rollback";
    case ReplayEvent::Kind::kLeak:
      return "leak";
    case ReplayEvent::Kind::kAbort:
      return "abort";
  }
  return "event";
}

// Where vehicle v was at t, on its straight-line track.
Vec3 PositionAt(const Replay& replay, uint32_t v, double t) {
  if (v >= replay.tracks.size() || replay.tracks[v].empty()) return Vec3{};
  const std::vector<TimedPoint>& track = replay.tracks[v];
  for (size_t i = 1; i < track.size(); ++i) {
    if (track[i].t < t) continue;
    const TimedPoint& a = track[i - 1];
    const TimedPoint& b = track[i];
    const double k = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1;
    return Vec3{a.x + (b.x - a.x) * k, a.y + (b.y - a.y) * k, 0};
  }
  return Vec3{track.back().x, track.back().y, 0};
}

// The symbol of one event at (x, y) px in the vehicle's colour.
std::string Symbol(ReplayEvent::Kind kind, double x, double y,
                   std::string_view c) {
  const std::string X = Num(x), Y = Num(y);
  switch (kind) {
    case ReplayEvent::Kind::kMineFound:
      return fmt::format(R"(<circle cx="{}" cy="{}" r="5" fill="{}"/>)", X, Y,
                         c);
    case ReplayEvent::Kind::kTargetDiscovered:
      return fmt::format(
          "<rect x=\"{}\" y=\"{}\" width=\"12\" height=\"12\" fill=\"none\" "
          "stroke=\"{}\" stroke-width=\"2\"/>",
          Num(x - 6), Num(y - 6), c);
    case ReplayEvent::Kind::kTargetInspected:
      return fmt::format(
          "<path d=\"M{} {}l4 4l8 -9\" fill=\"none\" stroke=\"{}\" "
          "stroke-width=\"2.5\"/>",
          Num(x - 6), Y, c);
    case ReplayEvent::Kind::kPrediction:
      return fmt::format(
          "<path d=\"M{} {}l5 9h-10z\" fill=\"none\" stroke=\"{}\" "
          "stroke-width=\"1.5\"/>",
          X, Num(y - 6), c);
    case ReplayEvent::Kind::kRollback:
      return fmt::format(
          "<path d=\"M{0} {1}l8 8m0 -8l-8 8\" stroke=\"{2}\" "
          "stroke-width=\"2\"/>",
          Num(x - 4), Num(y - 4), c);
    case ReplayEvent::Kind::kLeak:
    case ReplayEvent::Kind::kAbort:
      return fmt::format(
                 "<circle cx=\"{}\" cy=\"{}\" r=\"7\" fill=\"#ffffff\" "
                 "stroke=\"{}\" "
                 "stroke-width=\"2\"/>",
                 X, Y, c) +
             Text(x - 2.5, y + 4, "!", "class=\"title\"");
  }
  return "";
}

std::string EventShapes(const Replay& replay, const Projection& p) {
  std::string out;
  for (const ReplayEvent& e : replay.events) {
    const Vec3 at = e.at_vehicle ? PositionAt(replay, e.vehicle, e.t) : e.at;
    out += fmt::format(
        "<g class=\"event {}\" data-t=\"{}\" data-vehicle=\"{}\"><title>{} "
        "s: {}</title>{}</g>\n",
        KindName(e.kind), Num(e.t), e.vehicle, Num(e.t), EscapeXml(e.text),
        Symbol(e.kind, p.X(at.x), p.Y(at.y), Colour(e.vehicle)));
  }
  return out;
}

std::string MineShapes(const Replay& replay, const Projection& p) {
  std::string out;
  for (size_t i = 0; i < replay.mines.size(); ++i) {
    out += fmt::format(
        "<circle class=\"mine\" id=\"mine-{}\" cx=\"{}\" cy=\"{}\" r=\"5\" "
        "fill=\"none\" stroke=\"#5d6d7e\" stroke-width=\"1.5\"><title>mine "
        "{}</title></circle>\n",
        i + 1, Num(p.X(replay.mines[i].x)), Num(p.Y(replay.mines[i].y)), i + 1);
  }
  return out;
}

std::string TrackShapes(const Replay& replay, const Projection& p) {
  std::string out;
  for (uint32_t v = 0; v < replay.tracks.size(); ++v) {
    std::vector<Vec3> points;
    for (const TimedPoint& q : replay.tracks[v])
      points.push_back({q.x, q.y, 0});
    const Vec3 end = PositionAt(replay, v, replay.end_s);
    out += fmt::format(
        "<polyline id=\"track-{0}\" class=\"vehicle-track\" points=\"{1}\" "
        "fill=\"none\" stroke=\"{2}\" stroke-width=\"2\" "
        "stroke-opacity=\"0.8\"/>\n<circle id=\"vehicle-{0}\" "
        "class=\"vehicle\" cx=\"{3}\" cy=\"{4}\" r=\"6\" fill=\"{2}\" "
        "stroke=\"#ffffff\" stroke-width=\"1.5\"/>\n",
        v, Points(p, points), Colour(v), Num(p.X(end.x)), Num(p.Y(end.y)));
  }
  return out;
}

// The vehicles' colours, in the map's top left corner.
std::string VehicleKey(const Plan& plan, const Replay& replay,
                       const Projection& p) {
  std::string out;
  for (uint32_t v = 0; v < replay.tracks.size(); ++v) {
    const double y = p.top() + 16 + 16 * static_cast<double>(v);
    out +=
        fmt::format(R"(<rect x="{}" y="{}" width="12" height="8" fill="{}"/>)",
                    Num(p.left() + 10), Num(y - 8), Colour(v));
    out += Text(p.left() + 28, y, plan.fleet[v].name, "class=\"label\"");
  }
  return out;
}

// Track points in pixels for the script: [[t,x,y],...] per vehicle.
std::string TrackData(const Replay& replay, const Projection& p) {
  std::string out = "[";
  for (size_t v = 0; v < replay.tracks.size(); ++v) {
    out += v ? ",[" : "[";
    for (size_t i = 0; i < replay.tracks[v].size(); ++i) {
      const TimedPoint& q = replay.tracks[v][i];
      out += fmt::format("{}[{},{},{}]", i ? "," : "", Num(q.t), Num(p.X(q.x)),
                         Num(p.Y(q.y)));
    }
    out += "]";
  }
  return out + "]";
}

std::string ReplaySvg(const Plan& plan, const Replay& replay,
                      const PlanGeometry& geometry, const Projection& p) {
  MapPage page;
  page.title =
      fmt::format("{}: simulated run, {} s",
                  plan.name.empty() ? "plan" : plan.name, Num(replay.end_s));
  // The plan faded under the run, so the vehicles' colours stand out.
  page.layers.push_back(
      {"plan", [&plan, &geometry](const Projection& q) {
         std::string out = "<g opacity=\"0.45\">\n";
         for (const MapLayer& layer : PlanLayers(plan, geometry, nullptr)) {
           out += "<g id=\"" + layer.id + "\">\n" + layer.draw(q) + "</g>\n";
         }
         return out + "</g>\n";
       }});
  page.layers.push_back(LabelLayer(plan, geometry, nullptr));
  page.layers.push_back({"mines", [&replay](const Projection& q) {
                           return MineShapes(replay, q);
                         }});
  page.layers.push_back({"tracks", [&replay](const Projection& q) {
                           return TrackShapes(replay, q);
                         }});
  page.layers.push_back({"events", [&replay](const Projection& q) {
                           return EventShapes(replay, q);
                         }});
  page.layers.push_back({"vehicle-key", [&plan, &replay](const Projection& q) {
                           return VehicleKey(plan, replay, q);
                         }});
  page.notes = {
      "grey rings: mines placed; filled dots: mines found (finder's colour)",
      "squares: targets discovered; ticks: targets inspected",
      "triangles: predictions; crosses: rollbacks; (!): leaks and aborts"};
  return ComposeSvg(p, page);
}

constexpr std::string_view kScript = R"(<script>
"use strict";
(function () {
  const slider = document.getElementById("time");
  const clock = document.getElementById("clock");
  const marks = document.querySelectorAll("[data-t]");
  function at(track, t) {
    for (let i = 1; i < track.length; ++i) {
      if (track[i][0] < t) continue;
      const a = track[i - 1], b = track[i];
      const k = b[0] > a[0] ? (t - a[0]) / (b[0] - a[0]) : 1;
      return [a[1] + (b[1] - a[1]) * k, a[2] + (b[2] - a[2]) * k];
    }
    const last = track[track.length - 1];
    return [last[1], last[2]];
  }
  function stamp(t) {
    const s = Math.floor(t), pad = (n) => String(n).padStart(2, "0");
    return pad(Math.floor(s / 3600)) + ":" + pad(Math.floor(s / 60) % 60) +
        ":" + pad(s % 60);
  }
  function show(t) {
    for (const m of marks) {
      m.setAttribute("visibility", Number(m.dataset.t) <= t ? "visible" : "hidden");
    }
    TRACKS.forEach(function (track, v) {
      if (track.length === 0) return;
      const here = at(track, t);
      const points = track.filter((q) => q[0] < t).map((q) => q[1] + "," + q[2]);
      points.push(here[0] + "," + here[1]);
      document.getElementById("track-" + v).setAttribute("points", points.join(" "));
      const dot = document.getElementById("vehicle-" + v);
      dot.setAttribute("cx", here[0]);
      dot.setAttribute("cy", here[1]);
    });
    clock.textContent = stamp(t);
    document.body.setAttribute("data-time", t.toFixed(2));
  }
  slider.addEventListener("input", function () { show(Number(slider.value)); });
  const given = /^#t=([0-9]+(?:\.[0-9]+)?)$/.exec(window.location.hash);
  const start = given ? Math.min(Number(given[1]), END) : END;
  slider.value = String(start);
  show(start);
})();
</script>
)";

std::string ReplayHtml(const Plan& plan, const Replay& replay,
                       const std::string& svg, const Projection& p) {
  std::string script(kScript);
  script.replace(script.find("TRACKS"), 6, TrackData(replay, p));
  for (size_t at; (at = script.find("END")) != std::string::npos;) {
    script.replace(at, 3, Num(replay.end_s));
  }
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta "
      "charset=\"utf-8\">\n<title>{0}: replay</title>\n<style>body {{ "
      "font-family: DejaVu Sans, Helvetica, sans-serif; margin: 8px; }} "
      "#controls {{ margin-bottom: 6px; }} #time {{ width: 420px; "
      "}}</style>\n</head>\n<body>\n<div id=\"controls\"><label "
      "for=\"time\">time</label> <input type=\"range\" id=\"time\" min=\"0\" "
      "max=\"{1}\" step=\"any\" value=\"{1}\"> <output "
      "id=\"clock\"></output></div>\n{2}{3}</body>\n</html>\n",
      EscapeXml(plan.name), Num(replay.end_s), svg, script);
}

}  // namespace

std::string WriteReplay(const Plan& plan, const Replay& replay,
                        ReplayFormat format) {
  const PlanGeometry geometry = GeometryOf(plan, true);
  Box bounds = geometry.bounds;
  for (const Vec3& m : replay.mines) bounds.Add(m.x, m.y);
  for (const auto& track : replay.tracks) {
    for (const TimedPoint& q : track) bounds.Add(q.x, q.y);
  }
  const Projection p = FitProjection(bounds);
  const std::string svg = ReplaySvg(plan, replay, geometry, p);
  return format == ReplayFormat::kSvg ? svg : ReplayHtml(plan, replay, svg, p);
}

}  // namespace biimaps::map
