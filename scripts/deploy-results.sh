#!/usr/bin/env bash
# Regenerates results/deploy/ (issue 12): the study of symmetry, rules, t-norm and start under
# chattering <= the study's heuristic set (paired rules) and effort <= 1.1x its, the four deploy
# compensators (configs/deploy/*.json, `ehstune --method cobyla`), their epsilon-constraint
# fronts, the bundled default config's tune, the effort-limit sweep (configs/deploy/effort.json)
# and results/deploy/README.md. Called by scripts/paper-results.sh; runs alone too.
# Usage: scripts/deploy-results.sh [BUILD_DIR]   (about 3 minutes on the 2-core machine with nothing else
# running, 15 or more when it is busy)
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
# The bundled default config ("profile": "deploy", the study's equal start): the README's first
# command (2000 evaluations per level) and issue 12's timing target (300 per level, < 10 s).
"$E" --method cobyla configs/default.json --out results/default.cobyla.json --threads 2 --quiet
"$E" --method cobyla configs/default.json --max-evals 300 --out results/deploy/default.cobyla.e300.json --threads 2 --quiet
# What holds SM back: the same SM configs under effort limits from 1.10x to 1.16x the heuristic's.
"$E" batch configs/deploy/effort.json --force --quiet
python3 scripts/deploy_table.py results/deploy/effort/*.json > results/deploy/effort.md
python3 scripts/deploy_table.py results/deploy/{fl,fl_grid,sm,sm_grid}.cobyla.json > results/deploy/deploy.md
python3 scripts/deploy_table.py results/deploy/study/*.json results/deploy/study_zero/*.json > results/deploy/study.md
python3 scripts/deploy_readme.py > results/deploy/README.md
echo "wrote results/deploy/README.md"
