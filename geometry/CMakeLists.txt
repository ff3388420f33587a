f2s_library(geometry
  SOURCES distance.cc polygon.cc box_grid.cc clearance.cc free_area_sweep.cc free_space.cc
  DEPS Eigen3::Eigen
  PRIVATE_DEPS CGAL::CGAL)
if(F2S_SANITIZE OR F2S_FUZZ)
  # CGAL's arrangement iterators downcast a face base to the derived face
  # type; UBSan's vptr check reports it on every free-area computation. It is
  # CGAL's design, not our code, so only this (the only CGAL) file skips vptr.
  set_source_files_properties(free_space.cc PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
