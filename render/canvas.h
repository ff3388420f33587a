#pragma once
// The drawing interface the plan, the legend and the report charts are
// built on, so that one piece of layout code feeds every output format:
// SvgCanvas (svg_canvas.h, our own writer) and CairoCanvas (cairo_canvas.h,
// PNG). Coordinates are device pixels, x to the right and y down; angles are
// radians in that frame (so increasing angle turns clockwise on screen).
//
// Groups carry a CSS class and an optional tooltip: the SVG writer turns
// them into <g class="..."><title>...</title>, so a reader (or a test) can
// find "every door arc" or "the label of the desk"; raster canvases ignore
// them except for the translation.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace f2s::render {

using Px = Eigen::Vector2d;

struct Rgba {
  double r = 0, g = 0, b = 0, a = 1;  // 0..1

  // "#RGB", "#RRGGBB" or "#RRGGBBAA"; `fallback` for anything else.
  static Rgba Hex(const std::string& hex, const Rgba& fallback = {0.5, 0.5, 0.5, 1});
  Rgba WithAlpha(double alpha) const { return {r, g, b, alpha}; }
  // Linear blend toward `other` by t in [0, 1].
  Rgba Mix(const Rgba& other, double t) const;
  double Luminance() const;       // relative, 0 (black) .. 1 (white)
  std::string HexRgb() const;     // "#rrggbb", alpha dropped
};

struct Stroke {
  Rgba color;
  double width = 1;
  std::vector<double> dash;  // on/off lengths in px; empty: solid
};

struct Paint {
  std::optional<Rgba> fill;
  std::optional<Stroke> stroke;

  static Paint Fill(const Rgba& c) { return {c, std::nullopt}; }
  static Paint Line(const Rgba& c, double width, std::vector<double> dash = {}) {
    return {std::nullopt, Stroke{c, width, std::move(dash)}};
  }
  static Paint FillLine(const Rgba& f, const Rgba& c, double width, std::vector<double> dash = {}) {
    return {f, Stroke{c, width, std::move(dash)}};
  }
};

enum class Anchor { kStart, kMiddle, kEnd };

struct Font {
  double size = 11;  // px
  bool bold = false;
  bool italic = false;
  bool monospace = false;
  Rgba color{0.1, 0.1, 0.1, 1};
  Anchor anchor = Anchor::kStart;
  std::optional<Rgba> halo;  // a 3 px outline behind the glyphs, for labels over drawings
};

// Width of `text` at `font` as the layout code assumes it (DejaVu Sans-like
// metrics): layout must not depend on the backend, so no canvas measures.
double EstimateTextWidth(const std::string& text, const Font& font);
// `text` cut to fit `max_width` px, ending in an ellipsis when cut.
std::string FitText(const std::string& text, const Font& font, double max_width);

class Canvas {
 public:
  virtual ~Canvas() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;

  // A named group translated by (dx, dy); groups nest.
  virtual void BeginGroup(const std::string& css_class, const std::string& tooltip = "", double dx = 0,
                          double dy = 0) = 0;
  virtual void EndGroup() = 0;
  // The next shape or text carries this class (SVG: class="..."), so a shape
  // can be named without a group of its own: "door-arc", "item-label".
  virtual void NextClass(const std::string& css_class) {}

  virtual void Rect(double x, double y, double w, double h, const Paint& paint) = 0;
  // A closed polygon, or an open polyline when `closed` is false (a polyline
  // is never filled).
  virtual void Poly(const std::vector<Px>& points, const Paint& paint, bool closed = true) = 0;
  virtual void Line(const Px& a, const Px& b, const Stroke& stroke) = 0;
  virtual void Circle(const Px& c, double radius, const Paint& paint) = 0;
  // A circular arc from angle a0 to a1 (either direction), stroked only.
  virtual void Arc(const Px& c, double radius, double a0, double a1, const Stroke& stroke) = 0;
  // Text with its baseline at `p`, rotated by `rotate_deg` about `p`.
  virtual void Text(const Px& p, const std::string& text, const Font& font, double rotate_deg = 0) = 0;
};

}  // namespace f2s::render
