# map/: pictures of where the vehicles go (docs/render.md, "The map view";
# docs/executor.md, "Replays"): the plan's geometry as SVG written here,
# PNG through librsvg and cairo, and replays of simulated runs. On top of
# compiler/, executor/ (the cost model's paths, the simulator's trace) and
# render/ (which goal a lint finding belongs to); used by cli/.
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0 cairo)
biimaps_library(biimaps_map
  graticule.cc
  map_view.cc
  plan_geometry.cc
  png.cc
  replay.cc
  replay_page.cc
  svg.cc
)
target_link_libraries(biimaps_map
  PUBLIC biimaps_compiler biimaps_executor biimaps_sim biimaps_render
  PRIVATE fmt::fmt PkgConfig::RSVG)
