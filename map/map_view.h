// SPDX-License-Identifier: Apache-2.0
// `biimaps render PLAN --view map`: the plan's geometry on a chart in plan
// metres (x east, y north; docs/render.md, "The map view"), as SVG whose
// bytes depend only on the plan and the options. A map is a stack of
// layers, each one <g> drawn by a function of the projection, so a layer
// that needs more than plan metres (a lat/lon grid, a replay's tracks)
// is one more entry in the stack.
#ifndef BIIMAPS_MAP_MAP_VIEW_H_
#define BIIMAPS_MAP_MAP_VIEW_H_

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/plan.h"
#include "map/plan_geometry.h"
#include "map/svg.h"
#include "render/render_options.h"

namespace biimaps::map {

// One layer: <g id="id"> holding what `draw` returns for the projection
// (SVG elements). Layers are drawn in order, later ones on top.
struct MapLayer {
  std::string id;
  std::function<std::string(const Projection&)> draw;
};

struct MapOptions {
  // Present: lint findings drawn as the tree view draws them (errors red,
  // warnings amber, codes in the goal's label and its tooltip), findings
  // without a place listed under the map, and a lint summary.
  std::optional<render::Marks> marks;
  // The plan has no errors, so the survey area (read through the
  // executor's goal graph) can be drawn.
  bool executable = true;
  // Drawn above the plan's geometry and below the goal labels.
  std::vector<MapLayer> overlays;
};

// The map of `plan` as an SVG document.
std::string WriteMapSvg(const Plan& plan, const MapOptions& options);

// The pieces WriteMapSvg is made of, for other maps of a plan (the sim
// replay, map/replay.h). The projection that fits `bounds` on the page.
Projection FitProjection(const Box& bounds);

// The plan's layers, bottom to top: survey area, template area, tracks
// and their symbols, launch points; `marks` (may be null) styles the
// goals with findings.
std::vector<MapLayer> PlanLayers(const Plan& plan, const PlanGeometry& geometry,
                                 const render::Marks* marks);
// The goal labels (name, and the codes of their findings).
MapLayer LabelLayer(const Plan& plan, const PlanGeometry& geometry,
                    const render::Marks* marks);

// A whole document: `title` above the map, the layers, a scale bar and a
// north arrow, then `notes` (one text line each) under it. `head` goes in
// as is right after the <svg> start tag (styles, scripts).
struct MapPage {
  std::string title;
  std::vector<MapLayer> layers;
  std::vector<std::string> notes;
  std::string head;
};
std::string ComposeSvg(const Projection& projection, const MapPage& page);

}  // namespace biimaps::map

#endif  // BIIMAPS_MAP_MAP_VIEW_H_
