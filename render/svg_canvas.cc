#include "render/svg_canvas.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

namespace f2s::render {

std::string XmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters other than tab and newline are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') out += ' ';
        else out += c;
    }
  }
  return out;
}

std::string SvgNum(double v) {
  if (!std::isfinite(v)) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

namespace {

std::string Opacity(const char* attr, double a) {
  if (a >= 0.999) return "";
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.3g", std::max(0.0, a));
  return std::string(" ") + attr + "=\"" + buf + "\"";
}

}  // namespace

SvgCanvas::SvgCanvas(int width, int height, const std::string& css_class, const std::string& title)
    : width_(width), height_(height) {
  out_ << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << width << "\" height=\"" << height
       << "\" viewBox=\"0 0 " << width << " " << height << "\"";
  if (!css_class.empty()) out_ << " class=\"" << XmlEscape(css_class) << "\"";
  out_ << " font-family=\"DejaVu Sans, Verdana, Arial, sans-serif\"";
  if (!title.empty()) out_ << " role=\"img\" aria-label=\"" << XmlEscape(title) << "\"";
  out_ << ">\n";
  if (!title.empty()) out_ << "  <title>" << XmlEscape(title) << "</title>\n";
}

void SvgCanvas::Indent() {
  for (int i = 0; i < depth_; ++i) out_ << "  ";
}

std::string SvgCanvas::ClassAttr() {
  if (next_class_.empty()) return "";
  std::string a = " class=\"" + XmlEscape(next_class_) + "\"";
  next_class_.clear();
  return a;
}

std::string SvgCanvas::StrokeAttrs(const Stroke& s) const {
  std::string a = " stroke=\"" + s.color.HexRgb() + "\"" + Opacity("stroke-opacity", s.color.a) +
                  " stroke-width=\"" + SvgNum(s.width) + "\" stroke-linejoin=\"round\"";
  if (!s.dash.empty()) {
    a += " stroke-dasharray=\"";
    for (size_t i = 0; i < s.dash.size(); ++i) a += (i ? " " : "") + SvgNum(s.dash[i]);
    a += "\"";
  }
  return a;
}

std::string SvgCanvas::PaintAttrs(const Paint& p) const {
  std::string a;
  if (p.fill) a += " fill=\"" + p.fill->HexRgb() + "\"" + Opacity("fill-opacity", p.fill->a);
  else a += " fill=\"none\"";
  if (p.stroke) a += StrokeAttrs(*p.stroke);
  return a;
}

void SvgCanvas::BeginGroup(const std::string& css_class, const std::string& tooltip, double dx, double dy) {
  Indent();
  out_ << "<g";
  if (!css_class.empty()) out_ << " class=\"" << XmlEscape(css_class) << "\"";
  if (dx != 0 || dy != 0) out_ << " transform=\"translate(" << SvgNum(dx) << " " << SvgNum(dy) << ")\"";
  out_ << ">\n";
  ++depth_;
  if (!tooltip.empty()) {
    Indent();
    out_ << "<title>" << XmlEscape(tooltip) << "</title>\n";
  }
}

void SvgCanvas::EndGroup() {
  assert(depth_ > 1 && "EndGroup without BeginGroup");
  --depth_;
  Indent();
  out_ << "</g>\n";
}

void SvgCanvas::Rect(double x, double y, double w, double h, const Paint& paint) {
  Indent();
  out_ << "<rect" << ClassAttr() << " x=\"" << SvgNum(x) << "\" y=\"" << SvgNum(y) << "\" width=\"" << SvgNum(w)
       << "\" height=\"" << SvgNum(h) << "\"" << PaintAttrs(paint) << "/>\n";
}

void SvgCanvas::Poly(const std::vector<Px>& points, const Paint& paint, bool closed) {
  Indent();
  out_ << (closed ? "<polygon" : "<polyline") << ClassAttr() << " points=\"";
  for (size_t i = 0; i < points.size(); ++i)
    out_ << (i ? " " : "") << SvgNum(points[i].x()) << "," << SvgNum(points[i].y());
  out_ << "\"";
  if (closed) {
    out_ << PaintAttrs(paint);
  } else {
    out_ << " fill=\"none\"";
    if (paint.stroke) out_ << StrokeAttrs(*paint.stroke) << " stroke-linecap=\"round\"";
  }
  out_ << "/>\n";
}

void SvgCanvas::Line(const Px& a, const Px& b, const Stroke& stroke) {
  Indent();
  out_ << "<line" << ClassAttr() << " x1=\"" << SvgNum(a.x()) << "\" y1=\"" << SvgNum(a.y()) << "\" x2=\""
       << SvgNum(b.x()) << "\" y2=\"" << SvgNum(b.y()) << "\"" << StrokeAttrs(stroke) << "/>\n";
}

void SvgCanvas::Circle(const Px& c, double radius, const Paint& paint) {
  Indent();
  out_ << "<circle" << ClassAttr() << " cx=\"" << SvgNum(c.x()) << "\" cy=\"" << SvgNum(c.y()) << "\" r=\""
       << SvgNum(radius) << "\"" << PaintAttrs(paint) << "/>\n";
}

void SvgCanvas::Arc(const Px& c, double radius, double a0, double a1, const Stroke& stroke) {
  Px p0 = c + radius * Px(std::cos(a0), std::sin(a0));
  Px p1 = c + radius * Px(std::cos(a1), std::sin(a1));
  int large = std::fabs(a1 - a0) > 3.14159265358979323846 ? 1 : 0;
  int sweep = a1 > a0 ? 1 : 0;  // y down: increasing angle is the positive-angle direction
  Indent();
  out_ << "<path" << ClassAttr() << " d=\"M " << SvgNum(p0.x()) << " " << SvgNum(p0.y()) << " A " << SvgNum(radius)
       << " " << SvgNum(radius) << " 0 " << large << " " << sweep << " " << SvgNum(p1.x()) << " " << SvgNum(p1.y())
       << "\" fill=\"none\"" << StrokeAttrs(stroke) << "/>\n";
}

void SvgCanvas::Text(const Px& p, const std::string& text, const Font& font, double rotate_deg) {
  Indent();
  out_ << "<text" << ClassAttr() << " x=\"" << SvgNum(p.x()) << "\" y=\"" << SvgNum(p.y()) << "\" font-size=\""
       << SvgNum(font.size) << "\"";
  if (font.monospace) out_ << " font-family=\"DejaVu Sans Mono, Menlo, Consolas, monospace\"";
  if (font.bold) out_ << " font-weight=\"bold\"";
  if (font.italic) out_ << " font-style=\"italic\"";
  if (font.anchor == Anchor::kMiddle) out_ << " text-anchor=\"middle\"";
  if (font.anchor == Anchor::kEnd) out_ << " text-anchor=\"end\"";
  out_ << " fill=\"" << font.color.HexRgb() << "\"" << Opacity("fill-opacity", font.color.a);
  if (font.halo)
    out_ << " stroke=\"" << font.halo->HexRgb() << "\"" << Opacity("stroke-opacity", font.halo->a)
         << " stroke-width=\"3\" stroke-linejoin=\"round\" paint-order=\"stroke\"";
  if (rotate_deg != 0)
    out_ << " transform=\"rotate(" << SvgNum(rotate_deg) << " " << SvgNum(p.x()) << " " << SvgNum(p.y()) << ")\"";
  out_ << ">" << XmlEscape(text) << "</text>\n";
}

std::string SvgCanvas::Finish(bool standalone) {
  while (depth_ > 1) EndGroup();
  out_ << "</svg>\n";
  std::string body = out_.str();
  return standalone ? "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + body : body;
}

}  // namespace f2s::render
