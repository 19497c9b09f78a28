#!/usr/bin/env python3
"""results/deploy/README.md from the deploy results (called by scripts/deploy-results.sh)."""
import json
import os

D = "results/deploy"


def g(x, p=4):
    return "–" if x is None else ("%." + str(p) + "g") % x


def load(f):
    return json.load(open(os.path.join(D, f)))


rows = [("fl", "FL", "paired", 0.05), ("fl_grid", "FL", "grid", 0.01), ("sm", "SM (sat)", "paired", 1.0),
        ("sm_grid", "SM (sat)", "grid", 0.001)]
print("""# Compensators an engineer would deploy

Made by `scripts/deploy-results.sh`. Every row is tuned with COBYLA (2 threads) from
`configs/deploy/<name>.json`, the "default config" rows from `configs/default.json` and the
"effort <= 1.13x" rows by `configs/deploy/effort.json` (below), **under two constraints**:
chattering at most the study's heuristic set's (paired rules, as in the study, on the same plant)
and effort at most 1.1 times its (1.13 times in the rows that say so) (`tuning.constraints`: `"chattering_max": "reference"`,
`"effort_max": {"reference": 1.1}`). Free symmetry; the paired rows score each candidate by the
median over 8 kv replicas (`tuning.replicas`), the grid rows on the nominal loop (not chaotic).
**MSE is the median over 16 fresh kv perturbations** (|d| <= 1e-9, none used by the search;
min–max beside it); "% of heuristic" divides it by the heuristic set's median on the same 16.
The issue's targets are beside each row; they are not all reached.
""")
print("| preset | rules | how | MSE fresh median (m²) | fresh min–max (m²) | % of heuristic | target | heuristic MSE (m²) | "
      "chattering tuned / heuristic (V/s) | effort tuned / heuristic (V²) | feasible | evaluations | wall time (s) | file (results/deploy/) |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")


def row(ctl, rules, how, f, target, evals=None, wall=None):
    d = load(f)
    fr = d["fresh_perturbations"]
    t, r = fr["tuned"]["mse"], fr["reference"]["mse"]
    ratio = 100 * fr["tuned_ratio_to_reference"]
    print("| %s | %s | %s | %s | %s–%s | %s %% | %s %% %s | %s | %s / %s | %s / %s | %s | %d | %s | `%s` |" % (
        ctl, rules, how, g(t["median"]), g(t["min"], 3), g(t["max"], 3), g(ratio, 3), g(target, 3),
        "(reached)" if ratio <= target else "(not reached)", g(r["median"]),
        g(d["tuned"]["metrics"]["chattering"]), g(d["reference"]["metrics"]["chattering"]),
        g(d["tuned"]["metrics"]["effort"]), g(d["reference"]["metrics"]["effort"]),
        "yes" if d.get("feasible") else "**no**", evals if evals is not None else d["evaluations"],
        g(wall if wall is not None else d["wall_time_s"], 3), f))


# The bundled default config: the study's equal start with "profile": "deploy".
for f, how in (("../default.cobyla.json", "default config"), ("default.cobyla.e300.json", "default config, 300 per level")):
    if os.path.exists(os.path.join(D, f)):
        row("FL", "paired", how, f, 0.05)
unconstrained = {}
for name, ctl, rules, target in rows:
    if os.path.exists(os.path.join(D, name + ".cobyla.json")):
        row(ctl, rules, "one tune", name + ".cobyla.json", target)
    pf = os.path.join(D, name + ".front", "pareto.json")
    if os.path.exists(pf):
        f = json.load(open(pf))
        unconstrained[name] = f["unconstrained"]
        # The chain's point at the reference level; evaluations and time: the whole chain up to it.
        for i, p in enumerate(f["points"]):
            if p["level"] == f["reference_chattering"]:
                docs = [load("%s.front/%s.cobyla.eps%d.json" % (name, name, k)) for k in range(i + 1)]
                row(ctl, rules, "epsilon chain", "%s.front/%s.cobyla.eps%d.json" % (name, name, i), target,
                    sum(x["evaluations"] for x in docs), sum(x["wall_time_s"] for x in docs))
    # SM under effort <= 1.13x instead of 1.1x (the effort the tracking needs: section below).
    ef = "effort/%s_effort113.json" % name
    if ctl.startswith("SM") and os.path.exists(os.path.join(D, ef)):
        row(ctl, rules, "one tune, **effort <= 1.13x** (not 1.1x)", ef, target)
print("""
"default config": `ehstune --method cobyla configs/default.json`, the README's first command: the
study's FL preset from its *equal* sets with `"tuning": {"profile": "deploy"}` (the settings of
this page in one key: free symmetry, the two limits, 8 replicas, 5 warm-started levels; 2000
evaluations per level at most). With `--max-evals 300` (300 per level) it meets the target in
under 10 s on 2 cores: `scripts/bench-deploy.sh build 300 3` prints the wall time and the ratio
of each run (9.3–9.7 s in five runs, 0.0458 %, nothing else running: a thin margin; 250 per level: 8.0 s but 0.051 %).
"one tune": `ehstune --method cobyla configs/deploy/<name>.json` (2000 evaluations at most); for
FL + paired rules `ehstune --method cobyla configs/deploy/fl.json --max-evals 300`, whose config
reaches the chattering limit through 5 warm-started levels from the uncompensated loop
(`tuning.continuation: 6`, 300 evaluations each). "epsilon chain": the level at
the heuristic set's chattering of `ehstune pareto configs/deploy/<name>.json --method cobyla
--levels 6 --max-evals 300`, whose levels climb from the uncompensated loop, each warm-started
from the one below (evaluations and time: the levels up to that one). For FL + paired rules,
starting smooth and loosening the chattering limit step by step finds a far better compensator
than one constrained search from the start set (0.05 % against 3.6 % of the heuristic MSE, the
study table below), which stays in the basin of the start's switching pattern; for SM, whose
searches all end on the effort limit, one search is better (and the effort limit is what
keeps SM from its targets: next section). Wall times: the 2-core machine, as the run found it
(`wall_time_s` of each file). Fresh median against nominal: within 0.5 % for every
"one tune" row (the FL + paired deploy point's 16 fresh MSEs span 0.0003 %: not a lucky rounding
path), 2.3 % for the FL chain point (its fresh min–max spans 10 %, stated beside it).
""")
print("One COBYLA search without a chattering limit (effort limit kept; the fronts' top level) ends at: " + "; ".join(
    "%s %s m² at %s V/s" % (k, g(u["fresh_mse_median"]), g(u["chattering"])) for k, u in unconstrained.items()) +
    ". Under the effort limit that is no better than the constrained points (a local search); the old "
    "unconstrained headline (results below, 0.1–0.2 % of the heuristic MSE, no effort limit) paid 290–440 V/s "
    "of chattering (FL) and 173–309 V/s (SM) and 20–45 % more effort for it.")
print("""

## The effort the tracking needs (why SM misses its targets at +10 %)

Both SM rows above end on the effort limit, 1.1 x the SM heuristic set's 10.37 V² = 11.41 V².
The same SM deploy configs tuned under looser effort limits (`ehstune batch configs/deploy/effort.json`:
F = 1.10 to 1.16 times the heuristic's, chattering <= its 54.86 V/s, 2000 evaluations at most), and
the FL grid config under the SM limits in V² (chattering <= 54.86 V/s, 5 warm-started levels):
""")
if os.path.exists(os.path.join(D, "effort.md")):
    print(open(os.path.join(D, "effort.md")).read())
print("""The SM MSE falls by three to four orders of magnitude between 11.41 and 11.72 V² (paired: 2.65 % to
0.0003 %, grid: 2 % to 0.0006 %),
and the FL grid compensator under the same limits in V² falls from 4.9 % to 0.09 % between
11.41 and 12.0 V² (% of the FL heuristic's MSE): about 11.7 V² (the FL heuristic set spends 11.69 V²) is the effort it takes to
follow this trajectory against this plant (valve gain, dead-zone, supply fluctuation); the SM
heuristic set spends 10.37 V² because it tracks less closely (1.62e-3 m²), so "+10 % of the
SM heuristic's effort" is below what close tracking needs. Within +13 % (11.72 V²) both SM
targets are met by a wide margin (paired 0.0003 % against 1 %, grid 0.0006 % against 0.001 %),
at chattering far below the heuristic's. Within +10 % they are not reached by any search here
(one search, the epsilon chain, the 26-row study, every start; for SM grid also
`ehstune --method cobyla --starts 8 configs/deploy/sm_grid.json`: 2.00 % after 12767 evaluations,
and `--method isres --max-evals 20000`: 6.5 %). A search cannot prove
that no point below 11.41 V² does better, but the steep fall of the MSE with the effort budget,
the same for three controller and rule-base combinations, puts the limit in the specification
rather than in the search. The 1.13x SM paired point's 16 fresh MSEs spread by 28 % (min–max
beside it): small absolute numbers on a chaotic loop. (The paired row at 1.16 is worse than the one at 1.13: one
local search per row, the chattering limit active there.)

## The study: which freedom the plant needs

Every combination tuned with COBYLA under the same two constraints (`configs/deploy/study.json`,
`configs/deploy/study_zero.json`: 500 evaluations each, one thread per job; the reference is the
heuristic set with paired rules throughout). Start "equal": the study's equal sets; "heuristic":
its heuristic set (for grid rules: expanded over the grid); "outputs 0": the heuristic centres
with every output 0, i.e. the uncompensated loop, which satisfies both constraints.
""")
print(open(os.path.join(D, "study.md")).read())
print("""Free symmetry beats odd symmetry in every pair (the valve dead-zone, -0.1 V / +1.5 V, is not
symmetric: an asymmetric set cancels its offset instead of switching around it). For FL the
heuristic start is the best; for SM, whose rows all end on the effort limit, the smooth
outputs-0 start. The min t-norm helps FL + paired (3.6 % against 8.4 % with product) and hurts
SM. The deploy configs take the best row of each preset and rule base.

These choices are one key, `"tuning": {"profile": "deploy"}` (README, `tuning.profile`): free
symmetry, chattering <= the reference set's (the start's without a reference) and effort <= 1.1x,
8 replicas for paired rules, 5 warm-started levels for FL + paired rules; every key can still be
set beside it. The bundled `configs/default.json` uses it. The built-in profile stays `"study"`
(odd symmetry, no limits, 1 replica): a resolved config leaves keys at their built-in values
out, so changing them would change what every stored config and tuned result means, and the
Ceres methods, which take no constraints, would fail on every config. An unconstrained tune
whose result chatters over 1.1x the reference's says so on stderr and names the profile.
`configs/deploy/*.json` spell the settings out, so `ehstune --method cobyla configs/deploy/fl.json`
gives the row above.

## Fronts (epsilon-constraint)

`ehstune pareto configs/deploy/<name>.json --method cobyla --levels 6 --max-evals 300`: the MSE
minimized under chattering <= each level (effort limit kept), levels evenly spaced from the
uncompensated loop to the unconstrained optimum plus the heuristic set's chattering, each level
warm-started from the one below. Full tables: `<name>.front/pareto.md`.
""")
for name, ctl, rules, _ in rows:
    try:
        f = load(name + ".front/pareto.json")
    except FileNotFoundError:
        continue
    pts = f["points"]
    print("- **%s, %s**: " % (ctl, rules) + "; ".join(
        "%s V/s: %s m²" % (g(p["chattering"]), g(p["fresh_mse_median"], 3)) for p in pts) +
        " (reference chattering %s V/s)" % g(f["reference_chattering"]))
