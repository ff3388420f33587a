#pragma once
// A Canvas that rasterizes with cairo into an ARGB image and encodes it as
// PNG. cairo stays inside cairo_canvas.cc: this header names none of its
// types.
#include <memory>
#include <string>

#include "render/canvas.h"

namespace f2s::render {

class CairoCanvas : public Canvas {
 public:
  // `scale` > 1 renders at a higher pixel density (the image is
  // width*scale x height*scale pixels; drawing coordinates stay the same).
  // The image starts white.
  CairoCanvas(int width, int height, double scale = 1.0);
  ~CairoCanvas() override;
  CairoCanvas(const CairoCanvas&) = delete;
  CairoCanvas& operator=(const CairoCanvas&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }
  void BeginGroup(const std::string& css_class, const std::string& tooltip = "", double dx = 0,
                  double dy = 0) override;
  void EndGroup() override;
  void Rect(double x, double y, double w, double h, const Paint& paint) override;
  void Poly(const std::vector<Px>& points, const Paint& paint, bool closed = true) override;
  void Line(const Px& a, const Px& b, const Stroke& stroke) override;
  void Circle(const Px& c, double radius, const Paint& paint) override;
  void Arc(const Px& c, double radius, double a0, double a1, const Stroke& stroke) override;
  void Text(const Px& p, const std::string& text, const Font& font, double rotate_deg = 0) override;

  // The image as PNG bytes. Throws std::runtime_error if cairo fails.
  std::string EncodePng();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

}  // namespace f2s::render
