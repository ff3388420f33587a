# render: plan views (SVG by our own writer, PNG by cairo) and HTML reports.
# cairo is included by cairo_canvas.cc only.
f2s_library(render
  SOURCES canvas.cc svg_canvas.cc cairo_canvas.cc plan.cc chart.cc html_report.cc
  DEPS f2s_checks f2s_solver
  PRIVATE_DEPS PkgConfig::CAIRO)
