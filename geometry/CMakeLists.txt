f2s_library(geometry
  SOURCES distance.cc polygon.cc
  DEPS Eigen3::Eigen)
