// SPDX-License-Identifier: Apache-2.0
// In-process layout and rendering of DOT text with Graphviz's libgvc
// (dot layout), for SVG and PNG output without running the `dot` program.
// Graphviz keeps global state, so calls are serialised by a mutex; its
// messages are captured into the result, never printed.
#ifndef BIIMAPS_RENDER_GRAPHVIZ_RENDERER_H_
#define BIIMAPS_RENDER_GRAPHVIZ_RENDERER_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/status.h"

namespace biimaps::render {

enum class ImageFormat : uint8_t { kSvg, kPng };

// "svg", "png".
std::string_view ImageFormatName(ImageFormat format);

// Lays `dot` out with the dot engine and renders it to `out` (replaced).
// Thread-safe. When Graphviz fails (bad DOT, a failed layout, a missing
// plugin) returns kRenderError, whose message says which step failed and
// what Graphviz said; `out` is then empty. When `warnings` is given,
// Graphviz's warnings are appended to it, one a line.
Status RenderDot(std::string_view dot, ImageFormat format, std::string& out,
                 std::vector<std::string>* warnings = nullptr);

}  // namespace biimaps::render

#endif  // BIIMAPS_RENDER_GRAPHVIZ_RENDERER_H_
