f2s_library(dsl
  SOURCES json_view.cc scene_io.cc room.cc category.cc persona_table.cc selector.cc
          constraint_kinds.cc constraints_io.cc resolve.cc implicit_constraints.cc
  DEPS f2s_geometry nlohmann_json::nlohmann_json Eigen3::Eigen)
