#!/usr/bin/env bash
# The checking stages of CI (tools/test.sh runs this after the Release tests), each with clang 14
# and the presets of CMakePresets.json; any finding, and any stage that runs nothing, exits 1.
#  asan  ASan+UBSan build (warnings as errors) of the tests and the libFuzzer targets; ctest runs
#        the [unit] cases: parsing, tables, laws row by row, I/O and the command line, where memory
#        errors and UB live (not mpi_study_ranks: several hundred CPU s instrumented, 291 up
#        to its kill of rank 0; its "kill rank 0" step, which once waited a fixed 60 s
#        for rank 1's checkpoint, now waits for the file as long as the launch lives;
#        `ctest --preset asan` runs it, leak checking off: CMakeLists.txt says why; its
#        resume found the checkpoint finding that a [unit] case now covers). Not the whole
#        suite: the [slow], [genesis] and study cases are long simulations (~10x slower
#        instrumented) whose code the [unit] cases already reach. Library false
#        positives are ignored per check and file in tests/sanitizers/ubsan.ignorelist (UBSan's
#        runtime suppressions do not apply with -fno-sanitize-recover).
#  fuzz  each tests/fuzz target for a fixed number of executions (-runs, -seed=1: the same inputs
#        every run, so its cost and its result do not depend on the machine's speed) on its seed
#        corpus, in the asan build (alone: the fuzz targets and the layers below them): a crash,
#        sanitizer report, leak, timeout (10 s) or out-of-memory (2 GB) fails, and so does a run
#        that executed fewer inputs than asked. The three targets run at once, one process each.
#        FUZZ_RUNS scales every count.
#  tsan  TSan build of engine, scenes and lab and the test files that hold the [threads] cases;
#        ctest runs those cases: the [determinism] cases that run the engine's parallel loops
#        (oneTBB) on worlds large enough to split into tasks (5,000 balls to the paper grain at
#        reduced size), at several thread counts: the broadphase, whole runs with and without
#        every extension, the bonding of scattered strengths, and the golden state hashes, whose
#        GCC values clang must give too (tests/test_golden_hashes.cpp says why one table serves
#        both). The other [determinism] cases compare one law's bits with another's, or a SIMD
#        target's with the scalar row (the Release stage runs them): under TSan they took 160
#        of the 310 CPU s, and the parallel loops they pass through (broadphase, bonding, the
#        step) are those the [threads] cases run at 1 and 2 threads. Debian's libtbb is not
#        instrumented: TSan would see none of the scheduler's synchronisation and report every
#        parallel loop body as a race with the code around the loop, in our frames, where no
#        libtbb-scoped suppression can tell it from a real race; so the stage first builds libtbb
#        itself with TSan from Debian's source of the installed version (tools/tsan_onetbb.sh,
#        into build-tsan/onetbb; it fails if the source cannot be fetched) and checks that the
#        tests load it. The engine has no std::thread backend to run the loops on instead.
# Both presets compile at -O1 with line tables only (-gline-tables-only): every frame of a report
# keeps its file and line, at 9-32 % less compile CPU per file than full -g (measured
# 2026-12-18 on four of the asan build's files, the Catch2 runner 50.0 -> 37.3 CPU s); a
# debugger session that wants variables sets CMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g.
# STAGES picks stages (default "asan fuzz tsan", what CI runs). CPU, clean folders, no ccache
# (README "Reliability"): the three stages 965 CPU s, 519 s of wall time, in the clean CI of
# 2026-12-18 (ae09ab5), where release took 952 and style 571: about 2,490 CPU s, 22 min.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
stages=${STAGES:-asan fuzz tsan}
# Executions per target: 96 s of CPU for the three (measured 2026-12-17 under ASan+UBSan, seed 1,
# so CI repeats the run of the README's table).
declare -A fuzz_runs=([scene]=300000 [dataset]=300000 [mesh]=450000)
scale=${FUZZ_RUNS:-1}

# Every case of the spec must be an entry of the checking build's ctest: a case in a test file
# that the build leaves out (GRAINFRAC_TEST_FILES) would otherwise go unchecked. The full suite
# of the Release build (build/, tools/test.sh's first stage) says which cases the spec matches.
all_cases_entered() {  # all_cases_entered PRESET SPEC
  local expected entries
  [[ -x build/grainfrac_tests ]] || { echo "test_sanitized: build/grainfrac_tests (Release) is needed" >&2; exit 1; }
  expected=$( (./build/grainfrac_tests "$2" --list-test-names-only || true) | grep -c .)
  entries=$(ctest --preset "$1" -N -L '^catch2$' | grep -c ' Test *#')  # not mpi_study_ranks
  if [[ "$expected" != "$entries" ]]; then
    echo "test_sanitized: $2 matches $expected cases of the suite but the $1 build has $entries" >&2
    exit 1
  fi
  echo "test_sanitized: $1: $entries $2 cases"
}

asan() {
  cmake --preset asan >/dev/null
  cmake --build --preset asan -j"$jobs"
  all_cases_entered asan '[unit]'
  ctest --preset asan -j"$jobs" --no-tests=error -L '^catch2$'
}

fuzz_target() {  # fuzz_target TARGET: its bounded run; prints its outcome, fails on a finding
  local target=$1 runs log executed
  runs=$((fuzz_runs[$target] * scale))
  log=build-asan/fuzz/$target.log
  rm -rf "build-asan/fuzz/$target" build-asan/fuzz/"$target"-*
  mkdir -p "build-asan/fuzz/$target"  # inputs the run adds go here, the checked-in seeds stay as they are
  echo "test_sanitized: fuzz_$target, $runs executions"
  if ! ASAN_OPTIONS=detect_leaks=1 ./build-asan/fuzz_"$target" -runs="$runs" -seed=1 -timeout=10 \
    -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 \
    -artifact_prefix=build-asan/fuzz/"$target"- "build-asan/fuzz/$target" tests/fuzz/corpus/"$target" \
    >"$log" 2>&1; then
    tail -n 60 "$log" >&2
    echo "test_sanitized: fuzz_$target found a failing input: $(ls build-asan/fuzz/"$target"-* 2>/dev/null)" >&2
    return 1
  fi
  executed=$(awk '/stat::number_of_executed_units/ { print $2 }' "$log")
  if ((${executed:-0} < runs)); then
    echo "test_sanitized: fuzz_$target executed ${executed:-no} inputs, expected $runs ($log)" >&2
    return 1
  fi
  echo "test_sanitized: fuzz_$target: $executed executions, $(ls "build-asan/fuzz/$target" | wc -l) new corpus inputs, no finding"
}

fuzz() {  # the three targets at once (each is one process on one core; -seed=1 keeps every run's inputs)
  local target failed=0
  local -A pid
  cmake --preset asan >/dev/null  # the asan stage's build; alone, only the fuzz targets' layers
  cmake --build --preset asan -j"$jobs" --target fuzz_scene fuzz_dataset fuzz_mesh
  mkdir -p build-asan/fuzz
  for target in scene dataset mesh; do
    fuzz_target "$target" &
    pid[$target]=$!
  done
  for target in scene dataset mesh; do
    wait "${pid[$target]}" || failed=1
  done
  ((failed == 0)) || exit 1
}

tsan() {
  bash tools/tsan_onetbb.sh build-tsan/onetbb
  cmake --preset tsan >/dev/null
  cmake --build --preset tsan -j"$jobs" --target grainfrac_tests
  # With Debian's uninstrumented libtbb every parallel loop would be reported as a race.
  [[ $(ldd build-tsan/grainfrac_tests) == *build-tsan/onetbb/lib/libtbb* ]] ||
    { echo "test_sanitized: build-tsan/grainfrac_tests does not load the TSan libtbb" >&2; exit 1; }
  all_cases_entered tsan '[threads]'
  ctest --preset tsan -j"$jobs" --no-tests=error
}

for s in $stages; do
  case $s in
    asan | fuzz | tsan) $s ;;
    *) echo "test_sanitized: unknown stage '$s' (asan, fuzz, tsan)" >&2; exit 2 ;;
  esac
  echo "test_sanitized: $s passed"
done
