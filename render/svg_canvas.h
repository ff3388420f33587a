#pragma once
// A Canvas that writes SVG 1.1 text, with no library: every shape is one
// element, every group a <g class> (with a <title> tooltip when given), text
// and attributes XML-escaped. `Finish` closes what is open and returns the
// document; with `standalone` false the XML declaration is left out so the
// result can be inlined into HTML.
#include <sstream>
#include <string>

#include "render/canvas.h"

namespace f2s::render {

class SvgCanvas : public Canvas {
 public:
  // `css_class` goes on the root <svg>; `title` becomes its <title>.
  SvgCanvas(int width, int height, const std::string& css_class = "", const std::string& title = "");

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

  void NextClass(const std::string& css_class) override { next_class_ = css_class; }

  std::string Finish(bool standalone = true);

 private:
  void Indent();
  std::string ClassAttr();
  std::string PaintAttrs(const Paint& paint) const;
  std::string StrokeAttrs(const Stroke& s) const;

  int width_, height_;
  int depth_ = 1;
  std::string next_class_;
  std::ostringstream out_;
};

// XML-escapes text or an attribute value (&, <, >, ", ').
std::string XmlEscape(const std::string& s);
// A pixel coordinate or length, at most 2 decimals, no trailing zeros.
std::string SvgNum(double v);

}  // namespace f2s::render
