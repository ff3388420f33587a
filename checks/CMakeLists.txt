f2s_library(checks
  SOURCES layout.cc check_context.cc check_util.cc spatial_checks.cc relation_checks.cc opening_checks.cc
          circulation_checks.cc zone_checks.cc ergonomic_checks.cc environment_checks.cc registry.cc evaluate.cc
          paper_tools.cc floor_area_bound.cc
  DEPS f2s_dsl f2s_geometry)
