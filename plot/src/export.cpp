// PDF and PNG figures: librsvg renders the SVG the plotting layer wrote into a cairo surface. The only file
// that sees librsvg and cairo.
#include <cairo-pdf.h>
#include <cairo.h>
#include <librsvg/rsvg.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "seahop/plot/figure.h"

namespace seahop {
namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

struct Handle {
  RsvgHandle* h = nullptr;
  ~Handle() {
    if (h) g_object_unref(h);
  }
};

// The figure read by librsvg, and its size in points (its width and height attributes are in inches).
void load(const std::string& svg, Handle* handle, double* w_pt, double* h_pt) {
  GError* err = nullptr;
  handle->h = rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &err);
  if (!handle->h) {
    const std::string what = err ? err->message : "unknown error";
    if (err) g_error_free(err);
    throw std::runtime_error("librsvg cannot read the figure: " + what);
  }
  rsvg_handle_set_dpi(handle->h, 72);  // one pixel of librsvg's a point
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle->h, w_pt, h_pt))
    throw std::runtime_error("the figure has no size in physical units");
}

void render(RsvgHandle* h, cairo_t* cr, double w, double hgt) {
  const RsvgRectangle viewport{0, 0, w, hgt};
  GError* err = nullptr;
  if (!rsvg_handle_render_document(h, cr, &viewport, &err)) {
    const std::string what = err ? err->message : "unknown error";
    if (err) g_error_free(err);
    throw std::runtime_error("librsvg cannot render the figure: " + what);
  }
}

}  // namespace

std::string svg_to_pdf(const std::string& svg) {
  Handle handle;
  double w = 0, h = 0;
  load(svg, &handle, &w, &h);
  std::string out;
  cairo_surface_t* surface = cairo_pdf_surface_create_for_stream(append, &out, w, h);
  cairo_t* cr = cairo_create(surface);
  render(handle.h, cr, w, h);
  cairo_destroy(cr);
  cairo_surface_finish(surface);  // writes the file's end
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error(std::string("cairo: ") + cairo_status_to_string(status));
  return out;
}

std::string svg_to_png(const std::string& svg, double dpi) {
  Handle handle;
  double w = 0, h = 0;
  load(svg, &handle, &w, &h);
  const int W = int(std::lround(w / 72 * dpi)), H = int(std::lround(h / 72 * dpi));
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, W, H);
  cairo_t* cr = cairo_create(surface);
  render(handle.h, cr, W, H);
  cairo_destroy(cr);
  std::string out;
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface, append, &out);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error(std::string("cairo: ") + cairo_status_to_string(status));
  return out;
}

}  // namespace seahop
