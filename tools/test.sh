#!/usr/bin/env bash
# The CI command (.ci/run runs exactly this) and the README's test command: installs what is
# missing, then runs the stages below in order; the first that fails ends the script non-zero.
# Each stage prints its CPU time (user + sys of everything it ran) as "stage NAME: ... CPU s".
#  release     GCC Release build of everything, warnings as errors in the project's own code
#              (GRAINFRAC_WERROR); every ctest entry (none found is a failure); ctest must have
#              one entry per Catch2 case (a name that CMake split would run nothing).
#  style       tools/check_style.sh: clang-format on every C++ file, clang-tidy on every .cpp,
#              tests/ included (the analyzer on tools/style_checked_files.txt), a job per core.
#  sanitizers  tools/test_sanitized.sh: the [unit] cases under ASan+UBSan, then one bounded
#              libFuzzer run per target in that build, then the [threads] cases under TSan
#              with a libtbb built with TSan from Debian's source (fetched from deb.debian.org:
#              CI needs the network there too); what each covers and why: there.
# Budget (CI: 2 cores, clean clone, no ccache): the whole script under 30 min of wall time (17 min 7 s
# measured on 2026-12-18 at b37ed82, README "Two commands"); the CPU per stage is in README "Reliability".
# --quick: the release stage only (a developer's loop; CI runs every stage).
set -euo pipefail
cd "$(dirname "$0")/.."
quick=false
[[ "${1:-}" == --quick ]] && quick=true
times_file=$(mktemp)
trap 'rm -f "$times_file"' EXIT
children_cpu() {  # sets cpu: user + sys CPU seconds of every child finished so far (bash's times,
  times >"$times_file"  # run in this shell: a subshell would count only its own children)
  cpu=$(awk 'NR == 2 { for (i = 1; i <= NF; ++i) { split($i, t, "m"); s += 60 * t[1] + t[2] } print s }' \
    "$times_file")
}
stage() {  # stage NAME COMMAND...: runs the command (set -e ends the script if it fails), prints its CPU
  local name=$1 cpu cpu0 wall0=$SECONDS
  shift
  children_cpu
  cpu0=$cpu
  "$@"
  children_cpu
  echo "test.sh: stage $name: $(awk -v a="$cpu0" -v b="$cpu" 'BEGIN { printf "%.0f", b - a }') CPU s" \
    "($((SECONDS - wall0)) s wall)"
}
release() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DGRAINFRAC_WERROR=ON
  cmake --build build -j"$(nproc)"
  ctest --test-dir build --output-on-failure --no-tests=error -j"$(nproc)"
  # Catch2 v2 exits with the number of cases it listed, which pipefail would take for a failure.
  local cases entries
  cases=$( (./build/grainfrac_tests --list-test-names-only || true) | grep -c .)
  entries=$(ctest --test-dir build -N -L '^catch2$' | grep -c ' Test *#')
  if [[ "$cases" != "$entries" ]]; then
    echo "test.sh: grainfrac_tests has $cases cases but ctest has $entries catch2 entries" >&2
    return 1
  fi
  echo "test.sh: $cases Catch2 cases, each one ctest entry"
}
bash tools/setup.sh
stage release release
$quick && exit 0
stage style bash tools/check_style.sh build
stage sanitizers bash tools/test_sanitized.sh
echo "test.sh: every stage passed"
