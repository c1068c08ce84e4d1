// SPDX-License-Identifier: Apache-2.0
#include "map/png.h"

#include <cairo.h>
#include <librsvg/rsvg.h>

#include <cmath>
#include <memory>

namespace biimaps::map {
namespace {

struct GObjectUnref {
  void operator()(RsvgHandle* h) const { g_object_unref(h); }
};
struct SurfaceDestroy {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDestroy {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

cairo_status_t AppendBytes(void* closure, const unsigned char* data,
                           unsigned int length) {
  static_cast<std::string*>(closure)->append(
      reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

Status Failed(std::string what, GError* error = nullptr) {
  if (error != nullptr) {
    what += std::string(": ") + error->message;
    g_error_free(error);
  }
  return {StatusCode::kRenderError, std::move(what)};
}

}  // namespace

Status SvgToPng(std::string_view svg, std::string& out) {
  out.clear();
  GError* error = nullptr;
  std::unique_ptr<RsvgHandle, GObjectUnref> handle(rsvg_handle_new_from_data(
      reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error));
  if (!handle) return Failed("librsvg could not read the SVG", error);
  gdouble width = 0, height = 0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &width,
                                                &height) ||
      !(width >= 1 && height >= 1 && width <= 32768 && height <= 32768)) {
    return Failed("the SVG has no usable pixel size");
  }
  const int w = static_cast<int>(std::ceil(width));
  const int h = static_cast<int>(std::ceil(height));
  std::unique_ptr<cairo_surface_t, SurfaceDestroy> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h));
  std::unique_ptr<cairo_t, ContextDestroy> cr(cairo_create(surface.get()));
  const RsvgRectangle viewport{0, 0, width, height};
  if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &error)) {
    return Failed("librsvg could not draw the SVG", error);
  }
  cairo_surface_flush(surface.get());
  if (cairo_surface_write_to_png_stream(surface.get(), AppendBytes, &out) !=
      CAIRO_STATUS_SUCCESS) {
    out.clear();
    return Failed("cairo could not encode the PNG");
  }
  return {};
}

}  // namespace biimaps::map
