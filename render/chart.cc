#include "render/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "render/svg_canvas.h"

namespace f2s::render {

namespace {

// About `n` round tick values covering [lo, hi].
std::vector<double> NiceTicks(double lo, double hi, int n) {
  std::vector<double> ticks;
  if (!(hi > lo)) return {lo};
  double raw = (hi - lo) / std::max(1, n);
  double mag = std::pow(10, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) { step = m * mag; break; }
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) ticks.push_back(std::fabs(t) < 1e-12 * step ? 0 : t);
  return ticks;
}

std::string TickLabel(double v, bool log) {
  char buf[32];
  if (log) {
    double p = std::pow(10, v);
    if (v >= -2 && v <= 4) std::snprintf(buf, sizeof buf, "%g", p);
    else std::snprintf(buf, sizeof buf, "1e%d", int(std::lround(v)));
    return buf;
  }
  double a = std::fabs(v);
  if (a != 0 && (a >= 1e5 || a < 1e-3)) std::snprintf(buf, sizeof buf, "%.0e", v);
  else std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

void DrawLineChart(Canvas* c, const ChartSpec& spec) {
  const Rgba ink = Rgba::Hex("#222222"), grid = Rgba::Hex("#e3e3e3"), muted = Rgba::Hex("#666666");
  double W = spec.width, H = spec.height;
  c->Rect(0, 0, W, H, Paint::Fill({1, 1, 1, 1}));
  Font title;
  title.size = 12;
  title.bold = true;
  double left = 58, right = 12, top = spec.title.empty() ? 10 : 26, bottom = 38;
  if (!spec.title.empty()) c->Text(Px(left, 16), FitText(spec.title, title, W - left - right), title);
  double pw = W - left - right, ph = H - top - bottom;

  // Data range (y in log10 when asked).
  double min_pos = std::numeric_limits<double>::infinity();
  for (const auto& s : spec.series)
    for (const auto& p : s.points)
      if (p.y() > 0) min_pos = std::min(min_pos, p.y());
  auto ty = [&](double y) {
    if (!spec.log_y) return y;
    return std::log10(std::max(y, std::isfinite(min_pos) ? min_pos : 1e-12));
  };
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : spec.series)
    for (const auto& p : s.points) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
      x0 = std::min(x0, p.x()); x1 = std::max(x1, p.x());
      y0 = std::min(y0, ty(p.y())); y1 = std::max(y1, ty(p.y()));
    }
  c->Rect(left, top, pw, ph, Paint::FillLine({1, 1, 1, 1}, grid, 1));
  if (x0 > x1) {
    Font f;
    f.color = muted;
    f.anchor = Anchor::kMiddle;
    c->Text(Px(left + pw / 2, top + ph / 2), spec.empty_text, f);
    return;
  }
  if (x1 - x0 < 1e-12) { x0 -= 0.5; x1 += 0.5; }
  if (y1 - y0 < 1e-12) {
    double d = spec.log_y ? 0.5 : std::max(1e-9, std::fabs(y0) * 0.1);
    y0 -= d;
    y1 += d;
  } else {
    double pad = 0.05 * (y1 - y0);
    y0 -= pad;
    y1 += pad;
  }
  if (spec.log_y) { y0 = std::floor(y0); y1 = std::ceil(y1); }
  auto X = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
  auto Y = [&](double y) { return top + ph - (y - y0) / (y1 - y0) * ph; };

  Font tf;
  tf.size = 10;
  tf.color = muted;
  // Grid and ticks.
  std::vector<double> yt;
  if (spec.log_y) {
    int span = int(std::lround(y1 - y0));
    int step = std::max(1, span / 5);
    for (double v = y0; v <= y1 + 1e-9; v += step) yt.push_back(v);
  } else {
    yt = NiceTicks(y0, y1, 5);
  }
  tf.anchor = Anchor::kEnd;
  for (double v : yt) {
    c->Line(Px(left, Y(v)), Px(left + pw, Y(v)), Stroke{grid, 1, {}});
    c->Text(Px(left - 5, Y(v) + 3.5), TickLabel(v, spec.log_y), tf);
  }
  tf.anchor = Anchor::kMiddle;
  for (double v : NiceTicks(x0, x1, 6)) {
    c->Line(Px(X(v), top + ph), Px(X(v), top + ph + 4), Stroke{muted, 1, {}});
    c->Text(Px(X(v), top + ph + 15), TickLabel(v, false), tf);
  }
  for (double m : spec.x_marks)
    if (m >= x0 && m <= x1) c->Line(Px(X(m), top), Px(X(m), top + ph), Stroke{Rgba::Hex("#b0b0b0"), 1, {3, 3}});
  c->Line(Px(left, top + ph), Px(left + pw, top + ph), Stroke{ink, 1, {}});
  c->Line(Px(left, top), Px(left, top + ph), Stroke{ink, 1, {}});
  Font lf;
  lf.size = 10.5;
  lf.color = ink;
  lf.anchor = Anchor::kMiddle;
  if (!spec.x_label.empty()) c->Text(Px(left + pw / 2, H - 6), spec.x_label, lf);
  if (!spec.y_label.empty()) c->Text(Px(13, top + ph / 2), spec.y_label + (spec.log_y ? " (log)" : ""), lf, -90);

  for (const auto& s : spec.series) {
    std::vector<Px> pts;
    for (const auto& p : s.points)
      if (std::isfinite(p.x()) && std::isfinite(p.y())) pts.emplace_back(X(p.x()), Y(ty(p.y())));
    if (pts.empty()) continue;
    c->BeginGroup("series", s.name);
    if (pts.size() == 1) c->Circle(pts[0], 2.5, Paint::Fill(s.color));
    else c->Poly(pts, Paint::Line(s.color, 1.8, s.dashed ? std::vector<double>{5, 3} : std::vector<double>{}), false);
    c->EndGroup();
  }
  // Legend, top right, when there is more than one series.
  std::vector<const ChartSeries*> named;
  for (const auto& s : spec.series) {
    bool seen = false;
    for (const auto* n : named) seen = seen || n->name == s.name;
    if (!seen && !s.name.empty()) named.push_back(&s);
  }
  if (named.size() > 1 && named.size() <= 6) {
    Font f;
    f.size = 10;
    double y = top + 14;
    for (const auto* sp : named) {
      const ChartSeries& s = *sp;
      double tw = EstimateTextWidth(s.name, f);
      double x = left + pw - tw - 30;
      c->Line(Px(x, y - 3.5), Px(x + 18, y - 3.5), Stroke{s.color, 2, s.dashed ? std::vector<double>{5, 3} : std::vector<double>{}});
      f.halo = Rgba{1, 1, 1, 0.85};
      c->Text(Px(x + 22, y), s.name, f);
      y += 14;
    }
  }
}

std::string LineChartSvg(const ChartSpec& spec) {
  SvgCanvas c(spec.width, spec.height, "f2s-chart", spec.title);
  DrawLineChart(&c, spec);
  return c.Finish(false);
}

}  // namespace f2s::render
