#!/usr/bin/env bash
# study_ranks.sh GRAINFRAC MPIEXEC: `grainfrac study` under mpirun gives the result files of the
# local run (ctest entry mpi_study_ranks, registered when grainfrac is built with MPI).
#   1. the three-case lattice study at 2 ranks and at 3 ranks (oversubscribed on 2 cores): every
#      file of every case and the study tables identical to the local run, wall times aside;
#   2. a rank killed while it runs a case: the launch ends, the rerun resumes, same files; and
#      rank 0 killed while rank 1 compresses a half-size case: the launcher stops rank 1 with
#      SIGTERM, its case saves a checkpoint, and the rerun continues it from there to the files
#      of the local run;
#   3. a one-case study on 3 ranks (more ranks than cases): the case as in the local run;
#   4. a study whose second case fails (a joint plane moved out of the grain): the failure is
#      reported by rank 0, the other case finishes, exit 1;
#   5. `grainfrac calibrate` on the lattice box with its seed spread over 2 ranks: the same
#      calibration.json (wall times aside) and calibrated.toml as the local run, and again when
#      rerun at 2 ranks into its folder, every run then read from the cache;
#   6. `grainfrac diagnose` on a three-curve data set, its simulations over 2 ranks: the same
#      diagnosis.json (wall times aside) as the local run.
# Every run is given the same relative output folder from its own working folder, so that the
# folder names the tables print are the same too.
set -euo pipefail
grainfrac=$(realpath "$1")
mpiexec=${2:-mpirun}
source_dir=$(realpath "$(dirname "$0")/../..")
study=$source_dir/scenes/studies/lattice_smoke.toml
scratch=$(mktemp -d "${TMPDIR:-/tmp}/grainfrac_mpi_XXXXXX")
trap 'rm -rf "$scratch"' EXIT
# OpenMPI refuses to start as root unless told that it is meant (CI containers run as root).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# One thread per rank and one case at a time per rank: the cases spread over the ranks.
ranks() { local n=$1; shift; "$mpiexec" -n "$n" --oversubscribe "$grainfrac" -t 1 "$@"; }

fail() { echo "study_ranks.sh: $*" >&2; exit 1; }

# wait_for COMMAND...: until COMMAND succeeds or the launch in the background ($launch) has
# ended, however long that takes (no fixed wait: under ASan a genesis takes several times
# longer, and a 60 s wait once ran out before rank 1's case had saved its checkpoint). Its
# status: COMMAND's, once more after the launch ended.
wait_for() {
  until "$@"; do
    kill -0 "$launch" 2>/dev/null || { "$@"; return; }
    sleep 0.02
  done
}

# The files of run folder $1 with the wall-time fields taken out, one line per file and line, so
# that two runs compare with one diff. The rank logs, the terminal logs beside the study folder and
# the PNGs (rendered from the .dat and .gp compared) are left out.
normalised() {
  (cd "$1" && find . -mindepth 2 -type f ! -path './*/logs/*' ! -name '*.png' | LC_ALL=C sort | while read -r f; do
    case "$f" in
      */summary.json) sed '/"wall_time_s": {/,/}/d' "$f" ;;
      */study.json) grep -v '"wall_s":' "$f" ;;
      */cases.csv) sed -E 's/,[^,]*,([^,]*)$/,\1/' "$f" ;;  # drop wall_s, the last but one column
      *) cat "$f" ;;
    esac | sed "s|^|$f: |"
  done)
}

same_as() {  # same_as REFERENCE RUN WHAT
  diff <(normalised "$1") <(normalised "$2") > "$scratch/diff.txt" || {
    head -20 "$scratch/diff.txt" >&2
    fail "$3: files differ from the local run"
  }
  echo "study_ranks.sh: $3: $(normalised "$2" | cut -d: -f1 | sort -u | wc -l) files identical to the local run"
}

mkdir -p "$scratch"/{local,n2,n3,kill,few_local,few,failing}
(cd "$scratch/local" && "$grainfrac" -t 1 study "$study" -j 1 --out lattice_smoke > log.txt 2>&1)
(cd "$scratch/n2" && ranks 2 study "$study" -j 1 --out lattice_smoke > log.txt 2>&1)
same_as "$scratch/local" "$scratch/n2" "2 ranks"
grep -q "0 skipped (done before), 3 ran, 0 failed" "$scratch/n2/log.txt" || fail "2 ranks: unexpected summary line"
grep -q "ETA" "$scratch/n2/log.txt" || fail "2 ranks: no progress line from rank 0"
for r in 0 1; do
  grep -q "job .* ran in" "$scratch/n2/lattice_smoke/logs/rank_$r.log" || fail "2 ranks: rank $r ran no case"
  grep -qE "cost: [0-9.]+ s of CPU coordinating|cost: [0-9.]+ s waiting for the next job" \
    "$scratch/n2/lattice_smoke/logs/rank_$r.log" || fail "2 ranks: rank $r's log does not say what the layer cost it"
done
(cd "$scratch/n3" && ranks 3 study "$study" -j 1 --out lattice_smoke > log.txt 2>&1)
same_as "$scratch/local" "$scratch/n3" "3 ranks"

# 2. Kill rank 1 as soon as it has taken a case; the launch ends; the rerun finishes the study.
cd "$scratch/kill"
ranks 2 study "$study" -j 1 --out lattice_smoke > log1.txt 2>&1 &
launch=$!
rank1_log=lattice_smoke/logs/rank_1.log
wait_for grep -q "taken" "$rank1_log" 2>/dev/null || true
pid=$(sed -nE 's/.*rank 1 of 2, pid ([0-9]+).*/\1/p' "$rank1_log" | tail -1)
[[ -n "$pid" ]] || fail "kill: no pid in $rank1_log"
kill -9 "$pid" 2>/dev/null || true
first=0
wait "$launch" || first=$?
ranks 2 study "$study" -j 1 --out lattice_smoke > log2.txt 2>&1
echo "study_ranks.sh: kill: the launch exited $first; the rerun: $(grep -o '[0-9]* skipped.* failed' log2.txt)"
cd "$scratch"
same_as "$scratch/local" "$scratch/kill" "a rank killed, then resumed"

# 2b. Two half-size cases (a genesis of seconds, then a compression of seconds): kill rank 0 as
# soon as rank 1's case has saved its checkpoint after the genesis, i.e. while it compresses.
# The platens move at a quarter of the half-size scene's speed, so that the compression lasts
# several times longer than the launcher takes to send its SIGTERM (at full speed, a loaded
# machine once let the case finish first).
two=$scratch/two_cases.toml
printf 'extends = "%s"\n[loading]\nplaten_speed_m_s = 1.425e-2\n' \
  "$(dirname "$study")/../paper/surface_defects_half.toml" > "$scratch/slow_half.toml"
sed 's/values = \[0, 10, 25\]/values = [0, 10]/; /crack_view/d; s|"\.\./paper/surface_defects_lattice.toml"|"'"$scratch"'/slow_half.toml"|' "$study" > "$two"
mkdir -p "$scratch"/{two_local,two_kill}
(cd "$scratch/two_local" && "$grainfrac" -t 1 study "$two" -j 2 --out two > log.txt 2>&1) ||
  { cat "$scratch/two_local/log.txt" >&2; fail "two half-size cases: the local run failed"; }
cd "$scratch/two_kill"
ranks 2 study "$two" -j 1 --out two > log1.txt 2>&1 &
launch=$!
checkpoint=two/surface/defect_percent_10/seed_1.partial/checkpoint.gfck
wait_for test -f "$checkpoint" ||
  { cat log1.txt two/logs/rank_1.log >&2; fail "kill rank 0: rank 1's case saved no checkpoint after its genesis"; }
pid=$(sed -nE 's/.*rank 0 of 2, pid ([0-9]+).*/\1/p' two/logs/rank_0.log | tail -1)
kill -9 "$pid" || fail "kill rank 0: rank 0 (pid $pid) had exited before rank 1's case compressed"
wait "$launch" && fail "kill rank 0: the launch exited 0"
grep -q "job 1 FAILED .*interrupted by signal 15" two/logs/rank_1.log ||
  { cat two/logs/rank_1.log >&2; fail "kill rank 0: rank 1's case was not stopped by SIGTERM with a checkpoint"; }
ranks 2 study "$two" -j 1 --out two > log2.txt 2>&1
grep -q "two/surface/defect_percent_10/seed_1 resumes from its checkpoint" two/logs/rank_*.log log2.txt ||
  fail "kill rank 0: the rerun did not continue the stopped case from its checkpoint"
cd "$scratch"
same_as "$scratch/two_local" "$scratch/two_kill" "rank 0 killed, rank 1's case continued from its checkpoint"

# 3. One case, three ranks.
sed 's/values = \[0, 10, 25\]/values = [10]/; /crack_view/d; s|"\.\./paper/|"'"$(dirname "$study")"'/../paper/|' "$study" > "$scratch/one_case.toml"
(cd "$scratch/few" && ranks 3 study "$scratch/one_case.toml" -j 1 --out lattice_smoke > log.txt 2>&1)
grep -q "1 ran, 0 failed" "$scratch/few/log.txt" || fail "1 case on 3 ranks: unexpected summary line"
case_folder=lattice_smoke/surface/defect_percent_10/seed_1
mkdir -p "$scratch/few_local/$(dirname "$case_folder")" "$scratch/few_only/$(dirname "$case_folder")"
cp -r "$scratch/local/$case_folder" "$scratch/few_local/$case_folder"
cp -r "$scratch/few/$case_folder" "$scratch/few_only/$case_folder"
same_as "$scratch/few_local" "$scratch/few_only" "1 case on 3 ranks"

# 4. The second case fails when it runs (a platen speed the run refuses after the genesis: a
# scene error would be refused for the whole study before any case runs); the first finishes;
# rank 0 reports the failure.
sed 's/key = "joints.activated_ratio"/key = "loading.platen_speed_m_s"/; s/values = \[0, 10, 25\]/values = [0.05, 1e6]/;
     s/scale = 0.01/scale = 1/; /crack_view/d; s|"\.\./paper/|"'"$(dirname "$study")"'/../paper/|' "$study" > "$scratch/failing.toml"
cd "$scratch/failing"
rc=0
ranks 2 study "$scratch/failing.toml" -j 1 --out failing > log.txt 2>&1 || rc=$?
[[ $rc -ne 0 ]] || fail "failing case: exit 0"
grep -q "1 ran, 1 failed" log.txt || { cat log.txt >&2; fail "failing case: unexpected summary line"; }
grep -q "case failed: failing/surface/defect_percent_1e+06/seed_1" log.txt || fail "failing case: not reported"
[[ -f failing/surface/defect_percent_1e+06/seed_1/error.txt ]] || fail "failing case: no error.txt"
[[ -f failing/surface/defect_percent_0.05/seed_1/summary.json ]] || fail "failing case: the other case did not finish"
echo "study_ranks.sh: failing case reported, the other finished (exit $rc)"

# 5. Calibration: every rank runs the same search, the seed spread goes over the ranks.
printf '[targets]\nmodulus_mpa = 500.0\npeak_mpa = 12.0\n' > "$scratch/targets.toml"
calibrate=(calibrate "$scratch/targets.toml" --scene "$source_dir/scenes/lattice_box.toml" --small-scale 0
           --full-runs 2 --seeds 2 -o calibration)
mkdir -p "$scratch/cal_local" "$scratch/cal_n2"
(cd "$scratch/cal_local" && "$grainfrac" -t 1 "${calibrate[@]}" > log.txt 2>&1) || true
(cd "$scratch/cal_n2" && ranks 2 "${calibrate[@]}" > log.txt 2>&1) || true
for f in calibration.json calibrated.toml; do
  [[ -f "$scratch/cal_local/calibration/$f" ]] || { cat "$scratch/cal_local/log.txt" >&2; fail "calibrate: no $f"; }
  diff <(grep -v '"wall_' "$scratch/cal_local/calibration/$f") <(grep -v '"wall_' "$scratch/cal_n2/calibration/$f") >&2 ||
    fail "calibrate: $f differs at 2 ranks"
done
grep -q '"seed_spread"' "$scratch/cal_n2/calibration/calibration.json" || fail "calibrate: no seed spread"
echo "study_ranks.sh: calibrate: calibration.json and calibrated.toml identical at 2 ranks"
# ... and rerun at 2 ranks into the same folder: every run read from its cache, the same files.
(cd "$scratch/cal_n2" && ranks 2 "${calibrate[@]}" > log2.txt 2>&1) || true
grep -q "model runs: 0 simulated" "$scratch/cal_n2/log2.txt" ||
  { cat "$scratch/cal_n2/log2.txt" >&2; fail "calibrate: the rerun at 2 ranks simulated runs its cache holds"; }
for f in calibration.json calibrated.toml; do
  diff <(grep -v '"wall_' "$scratch/cal_local/calibration/$f") <(grep -v '"wall_' "$scratch/cal_n2/calibration/$f") >&2 ||
    fail "calibrate: $f differs after the rerun from the cache at 2 ranks"
done
echo "study_ranks.sh: calibrate: the rerun at 2 ranks read every run from the cache, same files"
# 6. Diagnosis: three synthetic curves (a parabola to the peak, then a linear fall), 100 balls.
data=$scratch/tiny_dataset
mkdir -p "$data"
printf '[dataset]\nname = "tiny"\n' > "$data/dataset.toml"
for t in a:5.7e-3:calibrate:15.0 b:5.7e-3:calibrate:15.2 c:5.7e-2:validate:15.6; do
  IFS=: read -r id speed role peak <<< "$t"
  awk -v peak="$peak" 'BEGIN { print "axial_strain,axial_stress_mpa"; E = 560; ep = 2 * peak / E
    for (k = 1; k <= 30; ++k) { e = 1.3 * ep * k / 30; s = e <= ep ? E * e * (1 - e / (2 * ep)) : peak * (1 - 3 * (e - ep) / ep)
      printf "%.6f,%.4f\n", e, (s > 0.5 ? s : 0.5) } }' > "$data/$id.csv"
  printf '\n[[test]]\nid = "%s"\nkind = "ucs"\ncurve = "%s.csv"\nplaten_speed_m_s = %s\ntemperature_c = 20.0\nrole = "%s"\n[test.specimen]\nshape = "hex_prism"\nheight_mm = 11.4\nside_mm = 5.7\n' \
    "$id" "$id" "$speed" "$role" >> "$data/dataset.toml"
done
diagnose=(diagnose "$data" --balls 100 --seeds 1 -o diagnosis)
mkdir -p "$scratch/diag_local" "$scratch/diag_n2"
(cd "$scratch/diag_local" && "$grainfrac" -t 1 "${diagnose[@]}" > log.txt 2>&1) ||
  { cat "$scratch/diag_local/log.txt" >&2; fail "diagnose: the local run failed"; }
(cd "$scratch/diag_n2" && ranks 2 "${diagnose[@]}" > log.txt 2>&1) ||
  { cat "$scratch/diag_n2/log.txt" >&2; fail "diagnose: the run on 2 ranks failed"; }
diff <(grep -vE '"(simulation_wall_s|wall_time_s)"' "$scratch/diag_local/diagnosis/diagnosis.json") <(grep -vE '"(simulation_wall_s|wall_time_s)"' "$scratch/diag_n2/diagnosis/diagnosis.json") >&2 ||
  fail "diagnose: diagnosis.json differs at 2 ranks"
[[ $(grep -c '^cause:' "$scratch/diag_n2/log.txt") -eq 1 ]] || fail "diagnose: not one result line on 2 ranks"
echo "study_ranks.sh: diagnose: diagnosis.json identical at 2 ranks"
echo "study_ranks.sh: all passed"
