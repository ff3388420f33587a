#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang-14 into build-fuzz, seeds
# their corpora from examples/*/ and tests/fixtures/, and runs each target in
# turn for SECONDS (default 60) with ASan + UBSan + LeakSanitizer.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]     TARGET: scene constraints json_extract
#
# Corpora grow in build-fuzz/corpus/<target>/ across runs; crashes, leaks and
# timeouts are written to build-fuzz/artifacts/<target>/ and make the script
# exit 1. Each run's log is build-fuzz/logs/<target>.log; the executions are
# printed at the end (stat::number_of_executed_units). F2S_FUZZ_JOBS sets the
# build parallelism (default 1: the machine is shared).
set -euo pipefail
cd "$(dirname "$0")/.."
# Same compiler cache across clones (see scripts/build.sh). This build has
# debug info (-g), for which ccache also hashes the working directory unless
# told not to: without NOHASHDIR every fresh clone (CI) rebuilds it cold.
export CCACHE_BASEDIR="$PWD"
export CCACHE_NOHASHDIR=1
export CCACHE_MAXSIZE="${CCACHE_MAXSIZE:-5G}"

SECONDS_PER_TARGET="${1:-60}"
shift || true
TARGETS=("$@")
if [ ${#TARGETS[@]} -eq 0 ]; then TARGETS=(scene constraints json_extract); fi
JOBS="${F2S_FUZZ_JOBS:-1}"
BUILD=build-fuzz
CXX_BIN="$(command -v clang++-14 || command -v clang++ || true)"
if [ -z "$CXX_BIN" ]; then
  echo "fuzz.sh: clang++-14 not found (apt-get install -y --no-install-recommends clang-14 libclang-rt-14-dev)" >&2
  exit 2
fi

cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$CXX_BIN" \
  -DF2S_FUZZ=ON -DBUILD_TESTING=OFF -DBUILD_BENCHMARKS=OFF >/dev/null
build_targets=()
for t in "${TARGETS[@]}"; do build_targets+=("fuzz_$t"); done
cmake --build "$BUILD" -j"$JOBS" --target "${build_targets[@]}"

# Seeds: copied into the corpus once per file name (a grown corpus is kept).
seed() {  # seed TARGET FILE...
  local dir="$BUILD/corpus/$1"
  shift
  mkdir -p "$dir"
  for f in "$@"; do
    [ -f "$f" ] || continue
    local name
    name="seed_$(echo "$f" | tr '/' '_')"
    [ -e "$dir/$name" ] || cp "$f" "$dir/$name"
  done
}
seed scene examples/*/scene.json tests/fixtures/*.scene.json tests/fixtures/bad_base.scene.json tests/fixtures/bad/scene_*.json
seed constraints examples/*/constraints.json tests/fixtures/*.constraints.json tests/fixtures/bad/constraints_*.json
seed json_extract fuzz/seeds/json_extract/* examples/*/constraints.json examples/*/scene.json
# Answers as models write them: JSON in a fence after prose, or after thinking.
mkdir -p "$BUILD/corpus/json_extract"
for ex in examples/*/; do
  name="$(basename "$ex")"
  f="$BUILD/corpus/json_extract/seed_fenced_$name"
  [ -e "$f" ] || { printf 'Here is the file.\n```json\n'; cat "$ex/constraints.json"; printf '\n```\n'; } >"$f"
  f="$BUILD/corpus/json_extract/seed_think_$name"
  [ -e "$f" ] || { printf '<think>Walls first, then {furniture}.</think>\n'; cat "$ex/scene.json"; } >"$f"
done

status=0
declare -A EXECS
for t in "${TARGETS[@]}"; do
  mkdir -p "$BUILD/artifacts/$t" "$BUILD/logs"
  log="$BUILD/logs/$t.log"
  echo "fuzz.sh: fuzz_$t for ${SECONDS_PER_TARGET} s (log $log)"
  set +e
  # detect_leaks: LeakSanitizer at exit of every input that allocated more
  # than it freed; -timeout flags inputs slower than 10 s as hangs.
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:symbolize=1" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    "$BUILD/fuzz/fuzz_$t" -max_total_time="$SECONDS_PER_TARGET" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -dict="fuzz/$t.dict" -artifact_prefix="$BUILD/artifacts/$t/" \
    "$BUILD/corpus/$t" >"$log" 2>&1
  rc=$?
  set -e
  execs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1 || true)"
  EXECS[$t]="${execs:-?}"
  if [ $rc -ne 0 ]; then
    echo "fuzz.sh: fuzz_$t FAILED (exit $rc); see $log and $BUILD/artifacts/$t/" >&2
    grep -E 'ERROR|SUMMARY|runtime error|terminate|Test unit written' "$log" | head -20 >&2 || true
    status=1
  fi
done
for t in "${TARGETS[@]}"; do
  echo "fuzz.sh: fuzz_$t: ${EXECS[$t]} executions in ${SECONDS_PER_TARGET} s, corpus $(ls "$BUILD/corpus/$t" | wc -l) inputs"
done
exit $status
