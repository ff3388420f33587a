# Header-only cost functors; the interface target carries the includes.
add_library(f2s_costs INTERFACE)
target_include_directories(f2s_costs INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(f2s_costs INTERFACE f2s_geometry Ceres::ceres)
