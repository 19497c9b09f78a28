#!/usr/bin/env bash
# Issue 12's performance target: a constrained COBYLA tune of the FL preset from the study's equal
# sets (configs/default.json: fl_equal with "profile": "deploy" = chattering <= the heuristic
# set's, effort <= 1.1x its, free symmetry, 8 kv replicas, 5 warm-started levels) to the target
# (fresh-perturbation median <= 0.05 % of the heuristic set's) in under 10 s on 2 cores.
# Usage: scripts/bench-deploy.sh [BUILD_DIR] [EVALS_PER_LEVEL] [REPEATS]   (prints one line per run)
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build}
N=${2:-300}
R=${3:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for i in $(seq 1 "$R"); do
  s=$(date +%s.%N)
  rc=0  # exit 1 = no feasible point: still print the run's line
  "$B/ehstune" --method cobyla configs/default.json --max-evals "$N" --threads 2 --out "$out/t.json" --quiet || rc=$?
  [ "$rc" -le 1 ] || exit "$rc"
  e=$(date +%s.%N)
  python3 - "$out/t.json" "$s" "$e" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
fp = d["fresh_perturbations"]
r = 100 * fp["tuned_ratio_to_reference"]
m = d["tuned"]["metrics"]
ref = d["reference"]["metrics"]
print("wall %.2f s (target < 10 s) | fresh median %.4g m^2 = %.4f %% of the heuristic's (target <= 0.05 %%: %s) | "
      "chattering %.4g / %.4g V/s, effort %.4g / %.4g V^2, feasible %s, %d evaluations" % (
          float(sys.argv[3]) - float(sys.argv[2]), fp["tuned"]["mse"]["median"], r, "met" if r <= 0.05 else "NOT met",
          m["chattering"], ref["chattering"], m["effort"], ref["effort"], d["feasible"], d["evaluations"]))
PY
done
