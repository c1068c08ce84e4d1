// SPDX-License-Identifier: Apache-2.0
// The drawing module (cli/draw_module_abi.h): render/'s Graphviz renderer
// and map/'s PNG writer behind a C entry point, built as the MODULE
// library biimaps_draw. No state of its own: every call goes straight to
// the libraries, which serialise Graphviz themselves.
#include <biimaps/version.h>

#include <cstdlib>
#include <cstring>
#include <new>
#include <string>

#include "cli/draw_module_abi.h"
#include "map/png.h"
#include "render/graphviz_renderer.h"

namespace {

// Copies `text` into malloc'd bytes for the caller; false when out of
// memory (then *out is empty).
bool Give(const std::string& text, BiimapsDrawBytes* out) {
  out->data = nullptr;
  out->size = 0;
  if (text.empty()) return true;
  out->data = static_cast<char*>(std::malloc(text.size()));
  if (out->data == nullptr) return false;
  std::memcpy(out->data, text.data(), text.size());
  out->size = text.size();
  return true;
}

// The result of a library call as the ABI returns it.
int Answer(const biimaps::Status& status, const std::string& bytes,
           BiimapsDrawBytes* out) {
  if (!status.ok()) {
    Give(status.message(), out);
    return 1;
  }
  if (!Give(bytes, out)) {
    Give("out of memory for the image", out);
    return 1;
  }
  return 0;
}

int RenderDot(const char* dot, size_t size, int format, BiimapsDrawBytes* out) {
  try {
    std::string image;
    const biimaps::Status status = biimaps::render::RenderDot(
        std::string_view(dot, size),
        format == 1 ? biimaps::render::ImageFormat::kPng
                    : biimaps::render::ImageFormat::kSvg,
        image);
    return Answer(status, image, out);
  } catch (const std::bad_alloc&) {
    Give("out of memory while rendering", out);
    return 1;
  }
}

int SvgToPng(const char* svg, size_t size, BiimapsDrawBytes* out) {
  try {
    std::string png;
    const biimaps::Status status =
        biimaps::map::SvgToPng(std::string_view(svg, size), png);
    return Answer(status, png, out);
  } catch (const std::bad_alloc&) {
    Give("out of memory while rendering", out);
    return 1;
  }
}

void FreeBytes(BiimapsDrawBytes* bytes) {
  std::free(bytes->data);
  bytes->data = nullptr;
  bytes->size = 0;
}

constexpr BiimapsDrawApi kApi{kBiimapsDrawAbiVersion, BIIMAPS_VERSION,
                              &RenderDot, &SvgToPng, &FreeBytes};

}  // namespace

extern "C" __attribute__((visibility("default"))) const BiimapsDrawApi*
biimaps_draw_api() {
  return &kApi;
}
