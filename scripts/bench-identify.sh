#!/usr/bin/env bash
# Wall time of `ehstune identify` on the README's benchmark (issue 16): 60 s of 1 kHz data from
# the test rig (tests/identify_test.cpp rig_json: the SM (sat) loop with valve dynamics and
# Coulomb friction), 1 um Gaussian position noise, 6 free parameters started 3 % off the truth.
# Prints the time of each of RUNS runs (default 3), the load average, and the fit's brief report.
# Usage: scripts/bench-identify.sh [EHSTUNE] [THREADS] [RUNS]
set -euo pipefail
ehstune=$(realpath "${1:-build/ehstune}")
threads=${2:-2}
runs=${3:-3}
src=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 - "$src" "$tmp" <<'PY'
import json, random, sys
src, tmp = sys.argv[1], sys.argv[2]
j = json.load(open(src + '/configs/paper/sm_sat_heuristic.json'))
j['simulation'] = {'horizon_s': 60.0, 'controller_rate_hz': 1000.0}
j['trajectory'] = {'amplitude': 0.05, 'omega': 2.0}
j['plant']['valve_time_constant_s'] = 0.005
j['plant']['coulomb_friction_N'] = 200.0
json.dump(j, open(tmp + '/truth.json', 'w'), indent=1)
s = json.loads(json.dumps(j))
p, f = s['plant'], 0.03
p['kv'] = 3e-6 * (1 + f); p['beta'] = 7e8 * (1 - f); p['valve_time_constant_s'] = 0.005 * (1 + f)
p['coulomb_friction_N'] = 200 * (1 - f); p['dead_zone']['delta_r'] = 1.5 * (1 + f); p['Ctp'] = 2e-12 * (1 + f)
json.dump(s, open(tmp + '/start.json', 'w'), indent=1)
PY
"$ehstune" simulate "$tmp/truth.json" --trace "$tmp/clean.csv" > /dev/null
python3 - "$tmp" <<'PY'
import random, sys
tmp = sys.argv[1]
rnd = random.Random(3)
lines = open(tmp + '/clean.csv').read().splitlines()
xi = lines[0].split(',').index('x')
with open(tmp + '/noisy.csv', 'w') as f:
    f.write(lines[0] + '\n')
    for l in lines[1:]:
        c = l.split(','); c[xi] = repr(float(c[xi]) + 1e-6 * rnd.gauss(0, 1)); f.write(','.join(c) + '\n')
PY
echo "bench-identify: $(nproc) cores, load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "command: ehstune identify start.json --data noisy.csv --threads $threads --free kv,beta,valve_time_constant_s,coulomb_friction_N,dead_zone.delta_r,Ctp"
for i in $(seq "$runs"); do
  /usr/bin/time -f "run $i: %e s wall, %U s user, %S s sys" "$ehstune" identify "$tmp/start.json" --data "$tmp/noisy.csv" \
    --threads "$threads" --free kv,beta,valve_time_constant_s,coulomb_friction_N,dead_zone.delta_r,Ctp \
    --out "$tmp/fit$i.json" 2> "$tmp/err$i" || { cat "$tmp/err$i" >&2; exit 1; }
  grep '^run ' "$tmp/err$i"
done
grep '^identify:' "$tmp/err1"
echo "bench-identify: load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
