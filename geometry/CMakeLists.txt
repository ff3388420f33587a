f2s_library(geometry
  SOURCES distance.cc polygon.cc clearance.cc free_space.cc
  DEPS Eigen3::Eigen
  PRIVATE_DEPS CGAL::CGAL)
