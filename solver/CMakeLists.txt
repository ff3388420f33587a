f2s_library(solver
  SOURCES pose_table.cc term_builder.cc moves.cc layout_solver.cc
  DEPS f2s_checks f2s_costs Ceres::ceres Threads::Threads)
