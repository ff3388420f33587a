#!/usr/bin/env bash
# Builds everything with AddressSanitizer + UndefinedBehaviorSanitizer
# (F2S_SANITIZE=ON, RelWithDebInfo, no benchmarks) into build-asan and runs
# the test suite there. Any ASan/UBSan/LeakSanitizer report fails the test
# that triggered it.
#
#   scripts/sanitize.sh [extra ctest arguments, e.g. -R dsl/]
#
# F2S_JOBS sets the build and ctest parallelism (default: nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
# Same compiler cache across clones (see scripts/build.sh). This build has
# debug info (-g), for which ccache also hashes the working directory unless
# told not to: without NOHASHDIR every fresh clone (CI) rebuilds it cold.
export CCACHE_BASEDIR="$PWD"
export CCACHE_NOHASHDIR=1
export CCACHE_MAXSIZE="${CCACHE_MAXSIZE:-5G}"
JOBS="${F2S_JOBS:-$(nproc)}"
BUILD=build-asan

cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DF2S_SANITIZE=ON -DBUILD_BENCHMARKS=OFF
cmake --build "$BUILD" -j"$JOBS"

# abort_on_error: the first report ends the process (SIGABRT), so the test fails.
# detect_leaks: LeakSanitizer at exit (on by default on x86_64 Linux).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# Third-party leaks that are not ours (fontconfig's process-wide cache).
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan.supp:print_suppressions=0}"
ctest --test-dir "$BUILD" --output-on-failure -j"$JOBS" "$@"
