#!/usr/bin/env python3
"""results/README.md's "Reduced-precision compensators" section (called by scripts/paper-results.sh):
the nominal MSE of every committed paper and deploy result with its compensator in double, float,
q31 and q15 (`ehstune simulate FILE --precision P`). Usage: scripts/precision_table.py EHSTUNE"""
import glob
import json
import subprocess
import sys

E = sys.argv[1]
FILES = sorted(glob.glob("results/paper/*.json")) + ["results/deploy/%s.cobyla.json" % n for n in ("fl", "fl_grid", "sm", "sm_grid")]


def mse(f, p):
    out = subprocess.run([E, "simulate", f, "--precision", p], check=True, capture_output=True, text=True).stdout
    return json.loads(out)["mse"]


HEAD = """## Reduced-precision compensators

What the float, q31 and q15 compensators of `ehstune export --format c --precision P` cost the
closed loop: the nominal MSE of every committed tuned result with the compensator evaluated
exactly as that C does (`fuzzy.precision`; the rest of the loop, plant and control law, stays in
double). The double column is the committed MSE, bit for bit. Command, per file and precision:

```sh
ehstune simulate results/deploy/sm.cobyla.json --precision q15   # or float, q31, double
```

"""
BULLETS = """- Grid rules are robust to quantization: q15 costs ≤ 0.4 % of the MSE except `deploy/fl_grid`
  (+25 %; q31 +10 %), whose smallest gap between e centres is 1/125 of its largest |centre|
  (q15: ~260 input steps across it).
- The FL loops with paired rules are the chaotic ones (docs/MODEL.md section 8): there *any*
  perturbation moves the MSE by percents, so a change of a few % says more about the loop than
  about the format. `fl_equal.crs2.s3` (+83 % with float, +73 % with q31) is the extreme case: its
  committed 1.23e-6 is the lowest of the tuned FL points, and every variant lands at 2.1–2.3e-6,
  the level of the others. q15's large changes where float and q31 change little (+56…73 % for
  `deploy/fl`, `fl_equal.cobyla`, `starts4.s1`) are quantization: their smallest gaps between
  centres are 1/100–1/800 of the largest |centre|, so the narrow inner sets get only 40–300 input
  steps, and next to the cell corners the error reaches a whole D_r (see the export's header).
- `deploy/sm` (SM, paired) moves by +14 % with float and q31 alike, well beyond its 16 fresh kv
  replicas (4.23–4.38e-5 m², [deploy/README.md](deploy/README.md)): the tuned point is sensitive
  to any change of d at the 1e-7 level, so a controller should be validated with the variant it
  runs (`--precision`), not with the double figure.
- Tuning with a reduced precision is refused (the search runs in double lanes and Jets); tune in
  double, then check the variant here.

"""
print(HEAD, end="")
print("| file (results/) | controller | rules, t-norm | MSE double (m²) | float | q31 | q15 |")
print("|---|---|---|---|---|---|---|")
for f in FILES:
    c = json.load(open(f))["config"]
    base = mse(f, "double")
    cells = ["%.4g (%s %%)" % (m, "%+.2g" % (100 * (m / base - 1))) for m in (mse(f, p) for p in ("float", "q31", "q15"))]
    print("| `%s` | %s | %s, %s | %.4g | %s |" % (f[len("results/"):], c["controller"]["type"].upper(), c["fuzzy"]["rules"],
                                            c["fuzzy"]["tnorm"], base, " | ".join(cells)))
print()
print(BULLETS, end="")
