# libFuzzer targets (issue 9, Hardening). Configured only with -DF2S_FUZZ=ON
# and clang, which instrument every library for coverage with ASan + UBSan
# (root CMakeLists.txt); scripts/fuzz.sh builds, seeds and runs them.
#
# Each target feeds one input to one loader and accepts exactly one way of
# failing: an f2s::InputError (bad input reported with its file and JSON
# pointer). Anything else that escapes (a nlohmann exception, std::bad_alloc,
# a sanitizer report, a crash) is a bug.
function(f2s_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(fuzz_${name} ${ARG_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_DEPS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

f2s_fuzzer(scene SOURCES scene_fuzzer.cc DEPS f2s_dsl)
f2s_fuzzer(constraints SOURCES constraints_fuzzer.cc DEPS f2s_dsl)
target_compile_definitions(fuzz_constraints PRIVATE
  F2S_FUZZ_SPARE_ROOM="${PROJECT_SOURCE_DIR}/examples/spare_room/scene.json")
# json_extract.cc alone, not all of f2s_llm (libcurl client, prompts): it
# needs only dsl/json_view.
f2s_fuzzer(json_extract SOURCES json_extract_fuzzer.cc ${PROJECT_SOURCE_DIR}/llm/json_extract.cc DEPS f2s_dsl)
