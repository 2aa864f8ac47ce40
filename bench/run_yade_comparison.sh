#!/usr/bin/env bash
# run_yade_comparison.sh: side-by-side throughput of Yade (JCFpm, shared/peers/yade_bonded_ucs.py)
# and grainfrac (bench/grainfrac_throughput, case "yade-sorted") on the same 10,887-ball packing
# (shared/peers/cache/yade_hexprism_paper_10887.spheres), at 1 and 2 threads, interleaved so that
# both codes see the same machine load. Not part of CI (it needs `apt-get install yade`).
#
# usage: bench/run_yade_comparison.sh BUILD_DIR [PASSES] [YADE_SECONDS]
set -euo pipefail
build=${1:?usage: run_yade_comparison.sh BUILD_DIR [PASSES] [YADE_SECONDS]}
passes=${2:-2}
secs=${3:-30}
here=$(cd "$(dirname "$0")/.." && pwd)
peers="$here/../shared/peers"
tool="$build/grainfrac_throughput"
command -v yade > /dev/null || { echo "run_yade_comparison: yade not installed (apt-get install -y yade)" >&2; exit 2; }
[[ -x "$tool" ]] || { echo "run_yade_comparison: $tool not built" >&2; exit 2; }
[[ -f "$peers/yade_bonded_ucs.py" ]] || { echo "run_yade_comparison: $peers/yade_bonded_ucs.py missing" >&2; exit 2; }

date -u
for pass in $(seq 1 "$passes"); do
  for j in 1 2; do
    yade_line=$(cd "$peers" && timeout 600 yade -n -x -j"$j" yade_bonded_ucs.py --specimen paper \
                  --steps 100000 --seconds "$secs" 2>&1 | grep '^SUMMARY' || true)
    gf_line=$("$tool" --case yade-sorted --threads "$j" --steps 2000 | grep '^yade-sorted')
    yade_sps=$(sed -n 's/.*s_per_step=\([0-9.e+-]*\).*/\1/p' <<< "$yade_line")
    gf_ms=$(awk '{print $9}' <<< "$gf_line")  # the median chunk: Yade's figure is a mean, not a best
    ratio=$(awk -v y="$yade_sps" -v g="$gf_ms" 'BEGIN { if (y > 0 && g > 0) printf "%.1f", y * 1e3 / g; else print "n/a" }')
    echo "pass $pass threads $j: yade s/step=${yade_sps:-FAILED}  grainfrac ms/step=$gf_ms  ratio(particle-steps/s grainfrac/yade)=$ratio"
    echo "  yade:      $yade_line"
    echo "  grainfrac: $gf_line"
  done
done
date -u
