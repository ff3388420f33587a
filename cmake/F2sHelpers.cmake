# One helper to add a library and one to add a test, so that every module is
# declared the same way and every test is registered as `module/test`
# (`ctest -R dsl/` runs the dsl tests).

# f2s_library(NAME SOURCES a.cc b.cc DEPS x y [PRIVATE_DEPS z])
function(f2s_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(f2s_${name} STATIC ${ARG_SOURCES})
  target_include_directories(f2s_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(f2s_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

# f2s_test(MODULE NAME SOURCES a_test.cc DEPS f2s_x)
function(f2s_test module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  set(target test_${module}_${name})
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  add_test(NAME ${module}/${name} COMMAND ${target})
  set_tests_properties(${module}/${name} PROPERTIES
    ENVIRONMENT "F2S_SOURCE_DIR=${PROJECT_SOURCE_DIR};F2S_BINARY=$<TARGET_FILE:f2s>"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()
