#!/usr/bin/env bash
# whole_curve_calibration.sh: the table of README "Calibrating to measured curves". A lab curve
# made by grainfrac itself at the paper's Tab. 3 (the half-size paper grain, platen speed
# 5.7e-2 m/s, a history row every 10 steps), Gaussian noise added to its stress (awk's rand,
# Box-Muller), each noisy copy calibrated from 340 MPa and 13.5 MPa with `--fit auto` and with
# the fit auto did not choose (`--seeds 1`: the search packing is the lab curve's). Prints, per
# noise level and draw, what auto chose and the calibrated modulus, stiffness ratio and strength
# against Tab. 3 for both fits. About 4 s per calibration on 2 cores. Not part of CI.
#
# usage: bench/whole_curve_calibration.sh BUILD_DIR [OUT_DIR] [DRAWS]
set -euo pipefail
build=${1:?usage: whole_curve_calibration.sh BUILD_DIR [OUT_DIR] [DRAWS]}
out=${2:-runs/whole-curve-calibration}
draws=${3:-5}
here=$(cd "$(dirname "$0")/.." && pwd)
grainfrac="$build/grainfrac"
[[ -x "$grainfrac" ]] || { echo "whole_curve_calibration: $grainfrac not built" >&2; exit 2; }
mkdir -p "$out"
out=$(cd "$out" && pwd)

cat > "$out/lab.toml" << EOF
extends = "$here/scenes/paper/intact.toml"
name = "half-intact-lab"
[grain]
height_mm = 5.70
side_mm = 2.85
[packing]
modulus_mpa = 424.0
stiffness_ratio = 1.175
[loading]
platen_speed_m_s = 5.7e-2
[output]
history_every_steps = 10
folder = "$out/lab-run"
vtk = false
EOF
cat > "$out/start.toml" << EOF
extends = "lab.toml"
name = "half-intact-start"
[material]
contact_modulus_mpa = 340.0
bond_modulus_mpa = 340.0
bond_tensile_strength_mpa = 13.5
bond_cohesion_mpa = 13.5
[platens]
modulus_mpa = 340.0
[output]
folder = "$out/start-run"
EOF
"$grainfrac" -t 2 run "$out/lab.toml" > "$out/lab.log"

# dataset NOISE DRAW DIR: the lab curve with noise of NOISE x its peak on every stress row
dataset() {
  mkdir -p "$3"
  awk -F, -v noise="$1" -v draw="$2" '
    NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    { strain[NR] = $col["axial_strain"]; stress[NR] = $col["axial_stress_Pa"] * 1e-6
      lateral[NR] = $col["lateral_strain"]; if (stress[NR] > peak) peak = stress[NR]; n = NR }
    END {
      srand(draw); pi = 3.14159265358979
      print "axial_strain,axial_stress_mpa,lateral_strain"
      for (k = 2; k <= n; ++k) {
        g = sqrt(-2 * log(1 - rand())) * cos(2 * pi * rand())
        printf "%.9g,%.9g,%.9g\n", strain[k], stress[k] + noise * peak * g, lateral[k]
      }
    }' "$out/lab-run/history.csv" > "$3/lab.csv"
  cat > "$3/dataset.toml" << EOF
[dataset]
name = "half-grain-noise-$1-draw-$2"
material = "grainfrac's half-size paper grain at Tab. 3, noise $1 of the peak"
[[test]]
id = "lab"
kind = "ucs"
curve = "lab.csv"
platen_speed_m_s = 5.7e-2
temperature_c = -40.0
[test.specimen]
shape = "hex_prism"
height_mm = 5.70
side_mm = 2.85
EOF
}

# calibrated FOLDER_LOG: modulus, stiffness ratio and strength errors against Tab. 3, in %
calibrated() {
  sed -n 's/^calibrated: contact modulus \([0-9.]*\) MPa.*stiffness ratio \([0-9.]*\), bond strengths \([0-9.]*\).*/\1 \2 \3/p' "$1" |
    awk '{ printf "%+6.2f %+6.2f %+6.2f", 100 * ($1 / 424 - 1), 100 * ($2 / 1.175 - 1), 100 * ($3 / 11.2 - 1) }'
}

date -u
echo "noise draw auto_chose | E-and-peak: modulus kappa strength (%) | whole curve: modulus kappa strength (%)"
for noise in 0.02 0.01 0.005 0.002 0.001 0; do
  for draw in $(seq 1 "$draws"); do
    data="$out/data-$noise-$draw"
    dataset "$noise" "$draw" "$data"
    for fit in auto features whole_curve; do
      "$grainfrac" -t 2 calibrate "$data" --scene "$out/start.toml" --fit "$fit" --seeds 1 \
        -o "$out/cal-$noise-$draw-$fit" > "$out/cal-$noise-$draw-$fit.log" 2>&1 || true
    done
    chose=$(grep -q '^grainfrac calibrate: fit the whole curves' "$out/cal-$noise-$draw-auto.log" && echo whole_curve ||
      echo features)
    echo "$noise $draw $chose | $(calibrated "$out/cal-$noise-$draw-features.log") |" \
      "$(calibrated "$out/cal-$noise-$draw-whole_curve.log")"
  done
done
