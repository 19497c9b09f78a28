#!/usr/bin/env bash
# Regenerates the committed tuning results under results/ and their tables in results/README.md,
# and the report of them in results/report/ (generated, not committed: .gitignore).
# Usage: scripts/paper-results.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build}
E="$B/ehstune"
out=results/paper
mkdir -p "$out" results/robust
run() { "$E" "$@" --quiet; }

# A. The methods on the study's presets (paired rules, odd symmetry, equal start, 2000 evaluations).
for c in fl_equal sm_sat_equal; do
  for m in cobyla ceres-lm direct-l; do run --method $m configs/paper/$c.json --out $out/$c.$m.json; done
done
# B. Rule bases: the same methods and budget from the equal start with grid rules.
for c in fl_equal_grid sm_sat_equal_grid; do
  for m in cobyla ceres-lm; do run --method $m configs/paper/$c.json --out $out/$c.$m.json; done
done
# C. The chaotic FL + paired loop over seeds: multi-start COBYLA and a stochastic global method.
for s in 1 2 3; do
  run --method cobyla --starts 4 --seed $s configs/paper/fl_equal.json --out $out/fl_equal.cobyla.starts4.s$s.json
  run --method crs2 --seed $s configs/paper/fl_equal.json --out $out/fl_equal.crs2.s$s.json
done
# D. Robust tuning: 9 training scenarios vs the nominal one, both checked on 16 held-out scenarios.
for c in fl_robust fl_nominal sm_robust sm_nominal; do
  run --method cobyla configs/robust/$c.json --out results/robust/$c.cobyla.json
done

# F. Deploy (issue 12): constrained tuning (chattering <= the heuristic set's, effort <= 1.1x),
#    the study of symmetry / rules / t-norm / start, the fronts; writes results/deploy/README.md.
bash scripts/deploy-results.sh "$B"

table() { "$E" summary "$@"; }
{
  cat <<'TXT'
# Tuning results

## Compensators an engineer would deploy

Tuned under chattering <= the study's heuristic set's and effort <= 1.1x its; MSE = median over
16 fresh kv perturbations. Study, fronts and commands: [deploy/README.md](deploy/README.md).

TXT
  sed -n '/^| preset/,/^$/p' results/deploy/README.md
  cat <<'TXT'
The sections below are the unconstrained tunings: their lower MSEs are paid in chattering (the
"chattering start → tuned" column), which the table above does not allow.

Made by `scripts/paper-results.sh` (the tuned JSON files are beside this file; every one replays
with `ehstune simulate FILE` to the MSE it reports). Settings: odd symmetry (9 free values: 3
centre increments per input and 3 rule outputs), bounds 4× the equal start, start = the study's
equal spacing, `--max-evals 2000` (COBYLA and the Ceres methods stop earlier on their own
tolerances), 2 threads. "heuristic" is the study's hand-spaced set with the same rule outputs,
evaluated on the same plant. Wall times are for the 2-core machine and vary with its load.
"kv sensitivity" is the spread of the tuned point's MSE under 8 perturbations of `kv` by up to
1e-9 relative: a few % means the optimum sits in a chaotic region of the loop. "MSE fresh median"
is the figure to quote: the median (min–max) over 16 fresh perturbations that no search used.

TXT
  python3 scripts/precision_table.py "$E"
  cat <<'TXT'
## Methods on the study's presets (paired rules)

TXT
  table $out/fl_equal.{cobyla,ceres-lm,direct-l}.json $out/sm_sat_equal.{cobyla,ceres-lm,direct-l}.json
  cat <<'TXT'

## Rule bases: paired (the study's) vs grid, equal start, same method and budget

TXT
  table $out/fl_equal.{cobyla,ceres-lm}.json $out/fl_equal_grid.{cobyla,ceres-lm}.json \
        $out/sm_sat_equal.{cobyla,ceres-lm}.json $out/sm_sat_equal_grid.{cobyla,ceres-lm}.json
  cat <<'TXT'

## The chaotic FL + paired loop over seeds

TXT
  table $out/fl_equal.cobyla.starts4.s{1,2,3}.json $out/fl_equal.crs2.s{1,2,3}.json
  cat <<'TXT'

## Robust tuning: held-out scenarios

Training: the nominal preset plus 8 Latin-hypercube scenarios (supply amplitude 4–12 %, frequency
0.02–0.2 Hz, phase, Mt ±20 %, beta ±20 %, kv ±2 %, dead-zone delta_l −0.4…0 V, delta_r 1…2 V);
held-out: 16 scenarios from the same ranges with another seed (configs/robust/). "nominal" rows
are tuned on the nominal preset alone and checked on the same 16 held-out scenarios.

TXT
  echo "| result | train MSE start (m²) | train MSE tuned (m²) | held-out MSE start | held-out MSE heuristic | held-out MSE tuned | generalization gap | held-out chattering tuned (V/s) |"
  echo "|---|---|---|---|---|---|---|---|"
  for f in results/robust/{fl,sm}_{nominal,robust}.cobyla.json; do
    python3 - "$f" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); v = d["validation"]
g = lambda x: "%.4g" % x
print("| %s | %s | %s | %s | %s | %s | %s | %s |" % (sys.argv[1].split("/")[-1].replace(".json", ""),
      g(d["start"]["objective"]), g(d["tuned"]["objective"]), g(v["start"]["objective"]),
      g(v["reference"]["objective"]), g(v["tuned"]["objective"]), g(v["generalization_gap"]),
      g(v["tuned"]["metrics"]["chattering"])))
PY
  done
} > results/README.md.tmp
mv results/README.md.tmp results/README.md
echo "wrote results/README.md"

# E. The report for the paper presets (Table 1 side by side, the study's figures, MFs, convergence);
#    not committed (docs/reports.md shows the command).
rm -rf results/report
"$E" report $out/fl_equal.{cobyla,direct-l,ceres-lm}.json $out/sm_sat_equal.{cobyla,direct-l,ceres-lm}.json \
     configs/paper/sm_sign.json configs/paper/sm_sat.json --out results/report
