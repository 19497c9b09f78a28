#!/usr/bin/env bash
# Regenerates results/deploy/ (issue 12): the study of symmetry, rules, t-norm and start under
# chattering <= the study's heuristic set (paired rules) and effort <= 1.1x its, the four deploy
# compensators (configs/deploy/*.json, `ehstune --method cobyla`), their epsilon-constraint
# fronts, and results/deploy/README.md. Called by scripts/paper-results.sh; runs alone too.
# Usage: scripts/deploy-results.sh [BUILD_DIR]   (about 15 minutes on the busy 2-core machine)
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build}
E="$B/ehstune"
mkdir -p results/deploy
"$E" batch configs/deploy/study.json --force --quiet
"$E" batch configs/deploy/study_zero.json --force --quiet
for c in fl fl_grid sm sm_grid; do
  # fl reaches its limit through 5 warm-started levels (tuning.continuation), 300 evaluations each
  evals=2000; [ $c = fl ] && evals=300
  "$E" --method cobyla configs/deploy/$c.json --max-evals $evals --out results/deploy/$c.cobyla.json --threads 2 --quiet
  "$E" pareto configs/deploy/$c.json --method cobyla --levels 6 --max-evals 300 --out-dir results/deploy/$c.front \
       --threads 2 --quiet > /dev/null
done
python3 scripts/deploy_table.py results/deploy/{fl,fl_grid,sm,sm_grid}.cobyla.json > results/deploy/deploy.md
python3 scripts/deploy_table.py results/deploy/study/*.json results/deploy/study_zero/*.json > results/deploy/study.md
python3 scripts/deploy_readme.py > results/deploy/README.md
echo "wrote results/deploy/README.md"
