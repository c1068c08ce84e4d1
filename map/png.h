// SPDX-License-Identifier: Apache-2.0
// SVG to PNG for the map view and replays: librsvg parses and draws the
// SVG map/ wrote onto a cairo image surface at its own size, and cairo
// encodes the PNG (docs/render.md, "The map view"). The same SVG gives
// the same PNG bytes on the same librsvg, cairo and fonts.
#ifndef BIIMAPS_MAP_PNG_H_
#define BIIMAPS_MAP_PNG_H_

#include <string>
#include <string_view>

#include "compiler/status.h"

namespace biimaps::map {

// Rasterises `svg` at its width and height attributes (pixels) into PNG
// bytes in `out` (replaced; empty on failure). The failure is a
// kRenderError saying which step failed and what the library said.
// Thread-compatible.
Status SvgToPng(std::string_view svg, std::string& out);

}  // namespace biimaps::map

#endif  // BIIMAPS_MAP_PNG_H_
