// SPDX-License-Identifier: Apache-2.0
// The images of `biimaps render`, through the drawing module
// (cli/draw_module_abi.h): the module is loaded with dlopen the first time
// an image is drawn, so every other command starts without Graphviz,
// librsvg and cairo (docs/performance.md, "Start-up").
#ifndef BIIMAPS_CLI_DRAW_MODULE_H_
#define BIIMAPS_CLI_DRAW_MODULE_H_

#include <string>
#include <string_view>

#include "compiler/status.h"

namespace biimaps::cli {

// Where the module is looked for: $BIIMAPS_DRAW_MODULE when it is set and
// not empty, else biimaps_draw.so in <libdir>/biimaps/modules as installed,
// found relative to the running executable (the build tree has the same
// layout). "" when the executable's own path cannot be read.
std::string DrawModulePath();

// DOT laid out and rendered as SVG (png false) or PNG by Graphviz in the
// module, as render::RenderDot does. A module that cannot be loaded (not
// there, not a biimaps drawing module, or built for another biimaps) is
// a kRenderError naming its path; so is Graphviz's failure. Thread-safe:
// the module is loaded once per path.
Status RenderDotInModule(std::string_view dot, bool png, std::string& out);

// `svg` as PNG by librsvg in the module (map::SvgToPng); errors as above.
Status SvgToPngInModule(std::string_view svg, std::string& out);

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_DRAW_MODULE_H_
