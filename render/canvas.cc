#include "render/canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace f2s::render {

namespace {

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Advance widths in em of DejaVu Sans, coarsely by class of glyph. The
// legend and the labels are laid out with these, for every backend.
double GlyphEm(unsigned cp, bool mono) {
  if (mono) return 0.602;
  if (cp == ' ') return 0.318;
  if (cp == 'i' || cp == 'l' || cp == 'j' || cp == '.' || cp == ',' || cp == ':' || cp == ';' || cp == '\'' ||
      cp == '|' || cp == '!')
    return 0.30;
  if (cp == 'f' || cp == 't' || cp == 'r' || cp == '(' || cp == ')' || cp == '[' || cp == ']' || cp == '-' ||
      cp == '/')
    return 0.40;
  if (cp == 'm' || cp == 'w') return 0.92;
  if (cp == 'M' || cp == 'W') return 0.95;
  if (cp >= 'A' && cp <= 'Z') return 0.70;
  if (cp >= '0' && cp <= '9') return 0.636;
  if (cp == '_') return 0.50;
  if (cp < 0x80) return 0.60;
  return 0.75;  // symbols and letters beyond ASCII
}

}  // namespace

Rgba Rgba::Hex(const std::string& hex, const Rgba& fallback) {
  if (hex.empty() || hex[0] != '#') return fallback;
  std::string h = hex.substr(1);
  for (char c : h)
    if (HexDigit(c) < 0) return fallback;
  auto byte = [&](size_t i) { return (HexDigit(h[i]) * 16 + HexDigit(h[i + 1])) / 255.0; };
  if (h.size() == 3) {
    return {HexDigit(h[0]) / 15.0, HexDigit(h[1]) / 15.0, HexDigit(h[2]) / 15.0, 1};
  }
  if (h.size() == 6) return {byte(0), byte(2), byte(4), 1};
  if (h.size() == 8) return {byte(0), byte(2), byte(4), byte(6)};
  return fallback;
}

Rgba Rgba::Mix(const Rgba& o, double t) const {
  return {r + (o.r - r) * t, g + (o.g - g) * t, b + (o.b - b) * t, a + (o.a - a) * t};
}

double Rgba::Luminance() const {
  auto lin = [](double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
  return 0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b);
}

std::string Rgba::HexRgb() const {
  auto q = [](double c) { return int(std::lround(std::clamp(c, 0.0, 1.0) * 255)); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", q(r), q(g), q(b));
  return buf;
}

double EstimateTextWidth(const std::string& text, const Font& font) {
  double em = 0;
  for (size_t i = 0; i < text.size();) {
    unsigned char c = static_cast<unsigned char>(text[i]);
    unsigned cp = c;
    size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : 4;
    if (len > 1) cp = 0x100;  // any non-ASCII code point
    em += GlyphEm(cp, font.monospace);
    i += len;
  }
  return em * font.size * (font.bold ? 1.08 : 1.0);
}

std::string FitText(const std::string& text, const Font& font, double max_width) {
  if (EstimateTextWidth(text, font) <= max_width) return text;
  const std::string ellipsis = "\xE2\x80\xA6";  // U+2026
  std::string cut = text;
  while (!cut.empty()) {
    // Drop one UTF-8 code point from the end.
    size_t i = cut.size() - 1;
    while (i > 0 && (static_cast<unsigned char>(cut[i]) & 0xC0) == 0x80) --i;
    cut.erase(i);
    if (EstimateTextWidth(cut + ellipsis, font) <= max_width) return cut + ellipsis;
  }
  return ellipsis;
}

}  // namespace f2s::render
