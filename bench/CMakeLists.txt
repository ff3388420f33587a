
# Exact checks (issue 3): full evaluations and single path_clearance checks.
add_executable(bench_checks check_bench.cc)
target_link_libraries(bench_checks PRIVATE f2s_checks benchmark::benchmark)
target_compile_definitions(bench_checks PRIVATE F2S_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
