#!/usr/bin/env bash
# Style gate of CI: every C++ file git tracks must be unchanged by clang-format (.clang-format),
# and every .cpp file git tracks, tests/ included, must have no clang-tidy finding (.clang-tidy), in
# the file or in a project header it includes, with the compile commands of the build folder
# given (default build/; a file that build does not compile, such as the serial ranks or a fuzz
# target, gets the command of its nearest neighbour, as clang-tidy infers it). The files of
# tools/style_checked_files.txt are checked too, with the clang static analyzer (clang-analyzer-*)
# on: the analyzer doubles the cost of a file, and that file says what the tree would cost.
# One clang-tidy per file, on $(nproc) jobs. Exit 1 naming each file that fails.
#   --analyzer  the analyzer on every file checked (about twice the CPU; not run by CI)
set -euo pipefail
cd "$(dirname "$0")/.."
analyze_all=false
while [[ "${1:-}" == --* ]]; do
  case $1 in
    --analyzer) analyze_all=true ;;
    *) echo "check_style: unknown option $1 (expected --analyzer)" >&2; exit 2 ;;
  esac
  shift
done
build=${1:-build}
mapfile -t formatted < <(git ls-files '*.cpp' '*.hpp' '*.h')
mapfile -t analyzed < <(grep -v '^#' tools/style_checked_files.txt | grep .)
mapfile -t sources < <(git ls-files '*.cpp')
if ((${#formatted[@]} == 0 || ${#sources[@]} == 0)); then  # outside a git checkout: nothing to check
  echo "check_style: git lists no C++ file" >&2
  exit 1
fi
if [[ ! -f "$build/compile_commands.json" ]]; then
  echo "check_style: $build/compile_commands.json is missing (configure the build first)" >&2
  exit 1
fi
# clang-tidy reads a copy of the compile commands without the precompiled headers of the build
# (CMakeLists.txt, GRAINFRAC_PCH): clang cannot load GCC's, and without the forced include each
# file is checked as written, so one that leaves out a header it uses fails to compile here. The
# headers' own compile entries go too, so a file the build leaves out gets a neighbour as before.
tidy_db=$(mktemp -d)
trap 'rm -rf "$tidy_db"' EXIT
jq '[.[] | select(.file | endswith("/cmake_pch.hxx.cxx") | not)
  | .command |= (gsub(" -Winvalid-pch"; "") | gsub(" -include [^ ]*/cmake_pch[.]hxx"; ""))]' \
  "$build/compile_commands.json" >"$tidy_db/compile_commands.json"
if grep -q cmake_pch "$tidy_db/compile_commands.json"; then
  echo "check_style: a precompiled header is left in the compile commands of $build" >&2
  exit 1
fi
status=0
for f in "${formatted[@]}"; do
  if ! clang-format-14 --dry-run --Werror "$f"; then
    echo "check_style: $f is not clang-format clean (run: clang-format-14 -i $f)" >&2
    status=1
  fi
done
for f in "${analyzed[@]}"; do
  if [[ ! -f "$f" ]]; then
    echo "check_style: $f of tools/style_checked_files.txt does not exist" >&2
    status=1
  fi
done
# One clang-tidy per file, output kept together. The compile commands are GCC's (the release
# build): clang is told to skip the warning options it does not know (-Wno-error=restrict of a
# -Werror build), which are no finding of the code. Headers: those under this folder only.
tidy_file() {  # tidy_file CHECKS FILE: prints the findings of FILE, fails if it has any
  local out
  if ! out=$(clang-tidy-14 --quiet -p "$tidy_db" --header-filter="^$PWD/" \
    --extra-arg=-Wno-unknown-warning-option --checks="$1" "$2" 2>/dev/null); then
    printf '%s\n' "$out"
    echo "check_style: clang-tidy findings in $2 (checks: .clang-tidy $1)" >&2
    return 1
  fi
}
export -f tidy_file
export tidy_db
checks_of() {  # the check override of a file: the analyzer off unless the file is listed
  if $analyze_all || printf '%s\n' "${analyzed[@]}" | grep -qxF "$1"; then
    echo ""  # no override: .clang-tidy's own set, the analyzer included
  else
    echo "-clang-analyzer-*"
  fi
}
for f in "${sources[@]}"; do printf '%s\0%s\0' "$(checks_of "$f")" "$f"; done |
  xargs -0 -n 2 -P "$(nproc)" bash -c 'tidy_file "$1" "$2"' _ || status=1
echo "check_style: ${#formatted[@]} files formatted, ${#sources[@]} tidy-checked with $build" \
  "(${#analyzed[@]} with the analyzer$($analyze_all && echo ", --analyzer: all"))"
exit $status
