# render/: diagrams of plans. DOT from our own writer; SVG and PNG laid out
# in-process by Graphviz's libgvc. Depends on compiler/ only.
biimaps_library(biimaps_render
  dot_text.cc
  dot_writer.cc
  goal_label.cc
  graphviz_renderer.cc
  legend.cc
  marks.cc
  plan_text.cc
  plan_view.cc
  title_block.cc
)
target_link_libraries(biimaps_render
  PUBLIC biimaps_compiler
  PRIVATE fmt::fmt PkgConfig::GVC)
