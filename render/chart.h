#pragma once
// A small line chart on a Canvas (the per-tier convergence plots of the
// HTML report): linear x, linear or log10 y, nice ticks, one polyline per
// series, optional vertical markers (e.g. where an outer iteration starts).
#include <string>
#include <vector>

#include "render/canvas.h"

namespace f2s::render {

struct ChartSeries {
  std::string name;
  std::vector<Px> points;  // data coordinates (x, y)
  Rgba color{0, 0.45, 0.7, 1};
  bool dashed = false;
};

struct ChartSpec {
  std::string title, x_label, y_label;
  bool log_y = false;  // non-positive values are clamped to the smallest positive one
  int width = 480, height = 260;
  std::vector<ChartSeries> series;
  std::vector<double> x_marks;  // vertical guide lines at these x
  std::string empty_text = "no data";
};

// Draws the chart filling (0, 0)-(width, height) of the canvas.
void DrawLineChart(Canvas* canvas, const ChartSpec& spec);
// The chart as an SVG element for inlining into HTML.
std::string LineChartSvg(const ChartSpec& spec);

}  // namespace f2s::render
