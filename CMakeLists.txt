cmake_minimum_required(VERSION 3.20)
project(function2scene VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the solver is numeric code and tests run it for real.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_TESTING "Build the GoogleTest suite" ON)
option(BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(F2S_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(F2S_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; implies ASan + UBSan)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(F2S_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(F2S_SANITIZE OR F2S_FUZZ)
  # Under ASan Eigen stops trusting glibc's 16-byte aligned malloc and frees
  # with its own offset scheme, while Debian's libceres allocates with plain
  # malloc: matrices crossing the library boundary (GradientChecker's
  # results) were then freed at the wrong address. malloc is 16-byte aligned
  # under ASan too, so say so.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

if(F2S_FUZZ)
  # Every library the targets reach is instrumented for coverage; only the
  # fuzz targets themselves link libFuzzer's main (fuzz/CMakeLists.txt).
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "F2S_FUZZ=ON needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14); see scripts/fuzz.sh")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g
                      -Wno-unknown-warning-option)
  add_link_options(-fsanitize=address,undefined)
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-array-bounds -Wno-stringop-overflow -Wno-maybe-uninitialized)
# nlohmann/json errors carry the JSON pointer of the offending value.
add_compile_definitions(JSON_DIAGNOSTICS=1)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(CGAL REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CURL REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

include(cmake/F2sHelpers.cmake)

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
endif()
if(BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(dsl)
add_subdirectory(generate)
add_subdirectory(geometry)
add_subdirectory(checks)
add_subdirectory(metrics)
add_subdirectory(costs)
add_subdirectory(solver)
add_subdirectory(llm)
add_subdirectory(render)
add_subdirectory(design)
add_subdirectory(cli)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(F2S_FUZZ)
  add_subdirectory(fuzz)
endif()
