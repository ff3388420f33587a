f2s_library(metrics
  SOURCES occupancy_grid.cc layout_metrics.cc
  DEPS f2s_checks)
