# Synthetic cases (rooms sized for N items, draft layouts, constraint files) for benchmarks and tests.
f2s_library(generate
  SOURCES room_generator.cc
  DEPS f2s_dsl nlohmann_json::nlohmann_json)
