// SPDX-License-Identifier: Apache-2.0
// The C interface between the `biimaps` executable and its drawing module
// (biimaps_draw.so, built from cli/draw_module.cc): Graphviz's layout of
// the tree view (render/graphviz_renderer.h) and librsvg's PNG of the map
// (map/png.h). Those libraries and the ~70 they pull in are loaded only by
// the commands that draw an image (docs/performance.md, "Start-up");
// cli/draw_module.h loads the module. Plain C types, so the module and
// the executable share no C++ object across the boundary.
#ifndef BIIMAPS_CLI_DRAW_MODULE_ABI_H_
#define BIIMAPS_CLI_DRAW_MODULE_ABI_H_

#include <cstddef>
#include <cstdint>

// Bumped whenever a field of BiimapsDrawApi changes.
inline constexpr uint32_t kBiimapsDrawAbiVersion = 1;

// The module's one exported symbol, biimaps_draw_api below.
inline constexpr const char* kBiimapsDrawEntry = "biimaps_draw_api";

extern "C" {

// Bytes the module allocated; give them back with free_bytes.
struct BiimapsDrawBytes {
  char* data;
  size_t size;
};

struct BiimapsDrawApi {
  uint32_t abi_version;         // kBiimapsDrawAbiVersion of the module
  const char* biimaps_version;  // BIIMAPS_VERSION it was built with
  // DOT laid out by Graphviz's dot engine and rendered as format 0 (SVG)
  // or 1 (PNG). Returns 0 with the image in *out, or non-zero with the
  // error message (render::RenderDot's) in *out.
  int (*render_dot)(const char* dot, size_t size, int format,
                    BiimapsDrawBytes* out);
  // An SVG document rendered to PNG by librsvg and cairo; as render_dot.
  int (*svg_to_png)(const char* svg, size_t size, BiimapsDrawBytes* out);
  void (*free_bytes)(BiimapsDrawBytes* bytes);
};

const BiimapsDrawApi* biimaps_draw_api();
}

#endif  // BIIMAPS_CLI_DRAW_MODULE_ABI_H_
