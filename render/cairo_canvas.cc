// The only translation unit that includes cairo.
#include "render/cairo_canvas.h"

#include <cairo.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace f2s::render {

struct CairoCanvas::Impl {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  int depth = 0;
};

namespace {

void SetColor(cairo_t* cr, const Rgba& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void ApplyStroke(cairo_t* cr, const Stroke& s) {
  SetColor(cr, s.color);
  cairo_set_line_width(cr, s.width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  if (s.dash.empty()) cairo_set_dash(cr, nullptr, 0, 0);
  else cairo_set_dash(cr, s.dash.data(), int(s.dash.size()), 0);
}

// Fills and/or strokes the current path.
void FinishPath(cairo_t* cr, const Paint& p) {
  if (p.fill) {
    SetColor(cr, *p.fill);
    if (p.stroke) cairo_fill_preserve(cr);
    else cairo_fill(cr);
  }
  if (p.stroke) {
    ApplyStroke(cr, *p.stroke);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
}

}  // namespace

CairoCanvas::CairoCanvas(int width, int height, double scale)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  int w = std::max(1, int(std::lround(width * scale))), h = std::max(1, int(std::lround(height * scale)));
  impl_->surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  impl_->cr = cairo_create(impl_->surface);
  if (cairo_status(impl_->cr) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cairo: ") + cairo_status_to_string(cairo_status(impl_->cr)));
  cairo_scale(impl_->cr, scale, scale);
  cairo_set_source_rgb(impl_->cr, 1, 1, 1);
  cairo_paint(impl_->cr);
  cairo_set_line_cap(impl_->cr, CAIRO_LINE_CAP_ROUND);
}

CairoCanvas::~CairoCanvas() {
  cairo_destroy(impl_->cr);
  cairo_surface_destroy(impl_->surface);
}

void CairoCanvas::BeginGroup(const std::string&, const std::string&, double dx, double dy) {
  cairo_save(impl_->cr);
  cairo_translate(impl_->cr, dx, dy);
  ++impl_->depth;
}

void CairoCanvas::EndGroup() {
  assert(impl_->depth > 0 && "EndGroup without BeginGroup");
  cairo_restore(impl_->cr);
  --impl_->depth;
}

void CairoCanvas::Rect(double x, double y, double w, double h, const Paint& paint) {
  cairo_rectangle(impl_->cr, x, y, w, h);
  FinishPath(impl_->cr, paint);
}

void CairoCanvas::Poly(const std::vector<Px>& points, const Paint& paint, bool closed) {
  if (points.empty()) return;
  cairo_t* cr = impl_->cr;
  cairo_move_to(cr, points[0].x(), points[0].y());
  for (size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x(), points[i].y());
  if (closed) {
    cairo_close_path(cr);
    FinishPath(cr, paint);
  } else {
    FinishPath(cr, Paint{std::nullopt, paint.stroke});
  }
}

void CairoCanvas::Line(const Px& a, const Px& b, const Stroke& stroke) {
  cairo_move_to(impl_->cr, a.x(), a.y());
  cairo_line_to(impl_->cr, b.x(), b.y());
  FinishPath(impl_->cr, Paint{std::nullopt, stroke});
}

void CairoCanvas::Circle(const Px& c, double radius, const Paint& paint) {
  cairo_new_sub_path(impl_->cr);
  cairo_arc(impl_->cr, c.x(), c.y(), radius, 0, 2 * 3.14159265358979323846);
  FinishPath(impl_->cr, paint);
}

void CairoCanvas::Arc(const Px& c, double radius, double a0, double a1, const Stroke& stroke) {
  cairo_new_sub_path(impl_->cr);
  if (a1 >= a0) cairo_arc(impl_->cr, c.x(), c.y(), radius, a0, a1);
  else cairo_arc_negative(impl_->cr, c.x(), c.y(), radius, a0, a1);
  FinishPath(impl_->cr, Paint{std::nullopt, stroke});
}

void CairoCanvas::Text(const Px& p, const std::string& text, const Font& font, double rotate_deg) {
  if (text.empty()) return;
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  cairo_select_font_face(cr, font.monospace ? "DejaVu Sans Mono" : "DejaVu Sans",
                         font.italic ? CAIRO_FONT_SLANT_ITALIC : CAIRO_FONT_SLANT_NORMAL,
                         font.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, font.size);
  cairo_translate(cr, p.x(), p.y());
  if (rotate_deg != 0) cairo_rotate(cr, rotate_deg * 3.14159265358979323846 / 180.0);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  double x = font.anchor == Anchor::kStart ? 0 : font.anchor == Anchor::kMiddle ? -0.5 * ext.x_advance : -ext.x_advance;
  cairo_move_to(cr, x, 0);
  cairo_text_path(cr, text.c_str());
  if (font.halo) {
    SetColor(cr, *font.halo);
    cairo_set_line_width(cr, 3);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_stroke_preserve(cr);
  }
  SetColor(cr, font.color);
  cairo_fill(cr);
  cairo_restore(cr);
}

namespace {
cairo_status_t AppendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}
}  // namespace

std::string CairoCanvas::EncodePng() {
  cairo_surface_flush(impl_->surface);
  std::string bytes;
  cairo_status_t st = cairo_surface_write_to_png_stream(impl_->surface, AppendToString, &bytes);
  if (st != CAIRO_STATUS_SUCCESS) throw std::runtime_error(std::string("cairo: PNG encoding failed: ") + cairo_status_to_string(st));
  return bytes;
}

}  // namespace f2s::render
