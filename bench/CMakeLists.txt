
# Exact checks (issue 3): full evaluations and single path_clearance checks.
add_executable(bench_checks check_bench.cc)
target_link_libraries(bench_checks PRIVATE f2s_checks benchmark::benchmark)
target_compile_definitions(bench_checks PRIVATE F2S_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Solver and repair loop (issue 6): examples, generated rooms N = 10..200, per-tier convergence.
add_executable(bench_solve solve_bench.cc)
target_link_libraries(bench_solve PRIVATE f2s_repair f2s_generate benchmark::benchmark)
target_compile_definitions(bench_solve PRIVATE F2S_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
