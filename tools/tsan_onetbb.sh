#!/usr/bin/env bash
# Builds oneTBB's libtbb with ThreadSanitizer for the tsan stage of tools/test_sanitized.sh.
# Why: Debian's libtbb is not instrumented, so TSan sees none of its scheduler's synchronisation
# (a task's spawn and steal, the wait at the end of a parallel loop) and reports every parallel
# loop body as racing with the code before and after the loop: 80 reports from a 20-line
# parallel_for/parallel_reduce program, their top frames in its own loop body. No suppression can
# tell those from a real race in our loops, so the TSan build links an instrumented libtbb.
# What: Debian's source of the installed libtbb-dev version (the same headers and ABI as the
# Release build), fetched with apt-get source through a private source list, index and cache
# (the system's apt configuration stays as it is and needs no deb-src line; dpkg-dev unpacks),
# built with oneTBB's own TBB_SANITIZE=thread option by clang 14; libtbb only (grainfrac uses
# neither tbbmalloc nor tbbbind). A source that cannot be fetched fails the script, never skips.
# tools/tsan_onetbb.sh PREFIX: installs into PREFIX, whose lib/cmake/TBB is the tsan preset's
# TBB_DIR; does nothing when PREFIX already holds that version.
set -euo pipefail
prefix=$(realpath -m "$1")
version=$(dpkg-query -W -f='${Version}' libtbb-dev)
if [[ -f "$prefix/version" && $(<"$prefix/version") == "$version" ]]; then
  echo "tsan_onetbb: oneTBB $version with TSan already in $prefix"
  exit 0
fi
work=$prefix-src
rm -rf "$prefix" "$work"
mkdir -p "$work/lists/partial"
codename=$(. /etc/os-release && echo "$VERSION_CODENAME")
keyring=/usr/share/keyrings/debian-archive-keyring.gpg
cat >"$work/sources.list" <<EOF
deb-src [signed-by=$keyring] http://deb.debian.org/debian $codename main
deb-src [signed-by=$keyring] http://deb.debian.org/debian $codename-updates main
deb-src [signed-by=$keyring] http://deb.debian.org/debian-security $codename-security main
EOF
apt_private=(-o Dir::Etc::SourceList="$work/sources.list" -o Dir::Etc::SourceParts=/dev/null
  -o Dir::State::Lists="$work/lists" -o Dir::Cache="$work/cache")
mkdir -p "$work/cache/archives/partial"
fail() {
  echo "tsan_onetbb: $1 (the tsan stage needs Debian's onetbb source: deb.debian.org reachable," \
    "dpkg-dev and debian-archive-keyring installed by tools/setup.sh)" >&2
  exit 1
}
# apt-get update exits 0 when an index cannot be fetched (a warning), so the check is the index.
apt-get "${apt_private[@]}" -qq update || fail "apt-get update of the deb-src lists failed"
compgen -G "$work/lists/*_Sources*" >/dev/null || fail "no deb-src index fetched for $codename"
(cd "$work" && apt-get "${apt_private[@]}" -qq source "onetbb=$version" >/dev/null) ||
  fail "cannot fetch or unpack the source of onetbb=$version (no longer in the archive? then upgrade libtbb-dev)"
source_dir=$(find "$work" -mindepth 1 -maxdepth 1 -type d -name 'onetbb-*')
[[ -f "$source_dir/CMakeLists.txt" ]] || fail "apt-get source left no onetbb source tree in $work"
cmake -S "$source_dir" -B "$work/build" -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_INSTALL_PREFIX="$prefix" -DTBB_SANITIZE=thread \
  -DTBB_TEST=OFF -DTBBMALLOC_BUILD=OFF -DTBB_DISABLE_HWLOC_AUTOMATIC_SEARCH=ON >/dev/null
cmake --build "$work/build" -j"$(nproc)"
cmake --install "$work/build" >/dev/null
echo "$version" >"$prefix/version"
rm -rf "$work"
echo "tsan_onetbb: oneTBB $version with TSan in $prefix"
