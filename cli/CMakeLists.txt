add_executable(f2s main.cc scene_inputs.cc report_table.cc validate_command.cc check_command.cc
               parse_command.cc solve_command.cc room_command.cc)
target_link_libraries(f2s PRIVATE f2s_dsl f2s_checks f2s_solver CLI11::CLI11 glog::glog)
target_link_libraries(f2s PRIVATE f2s_llm)
# render (issue 8): f2s render, and --html on f2s solve
target_sources(f2s PRIVATE render_command.cc)
target_link_libraries(f2s PRIVATE f2s_render)
# generate (issue 5): f2s generate, synthetic cases for benchmarks and tests
target_sources(f2s PRIVATE generate_command.cc)
target_link_libraries(f2s PRIVATE f2s_generate)
# repair (issue 6): f2s repair (the paper's loop) and f2s compare (solver vs repair)
target_sources(f2s PRIVATE repair_command.cc compare_command.cc)
target_link_libraries(f2s PRIVATE f2s_repair)
# design (issue 7): f2s design, brief -> room -> draft -> constraints -> solve -> judges -> reports
target_sources(f2s PRIVATE design_command.cc)
target_link_libraries(f2s PRIVATE f2s_design)
# tool: the paper's evaluation tools on the exact geometry
target_sources(f2s PRIVATE tool_command.cc)
# metrics: layout metrics without a constraint file
target_sources(f2s PRIVATE metrics_command.cc)
target_link_libraries(f2s PRIVATE f2s_metrics)
