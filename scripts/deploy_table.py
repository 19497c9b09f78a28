#!/usr/bin/env python3
"""Markdown table of constrained tuned results (issue 12): fresh-perturbation median MSE against
the reference (the study's heuristic set, paired rules), chattering and effort against its, and
feasibility. Usage: scripts/deploy_table.py RESULT.json..."""
import json
import sys


def g(x, p=4):
    return "–" if x is None else ("%." + str(p) + "g") % x


print("| result | rules | t-norm | symmetry | start | MSE fresh median (m²) | fresh min–max (m²) | % of heuristic | "
      "MSE nominal (m²) | chattering (V/s) | heuristic's | effort (V²) | heuristic's | feasible | evaluations |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for f in sys.argv[1:]:
    d = json.load(open(f))
    if not isinstance(d, dict) or "fresh_perturbations" not in d:
        continue  # a batch summary, or a result from before fresh perturbations
    cfg = d["config"]
    fr = d["fresh_perturbations"]
    t, r = fr["tuned"], fr.get("reference")
    ratio = fr.get("tuned_ratio_to_reference")
    name = f.split("/")[-1].replace(".json", "")
    # The start set as the result stores it: outputs all 0 (the uncompensated loop), the
    # reference's centres (the heuristic set; for grid rules the outputs differ), or the equal one.
    sf, rf = d["start"].get("fuzzy", {}), (d.get("reference") or {}).get("fuzzy", {})
    flat = [v for o in sf.get("outputs", []) for v in (o if isinstance(o, list) else [o])]
    if sf and not any(flat):
        start = "heuristic, outputs 0" if rf and sf["centers_e"] == rf["centers_e"] else "outputs 0"
    elif sf and rf and sf["centers_e"] == rf["centers_e"] and sf["centers_de"] == rf["centers_de"]:
        start = "heuristic"
    elif sf:
        start = "equal"
    else:  # a result from before the start set was stored: its job name says
        start = "heuristic" if "heuristic" in name else ("outputs 0" if "zero" in name else "equal")
    print("| %s | %s | %s | %s | %s | %s | %s–%s | %s | %s | %s | %s | %s | %s | %s | %d |" % (
        name, cfg["fuzzy"]["rules"], cfg["fuzzy"]["tnorm"], cfg["tuning"]["symmetry"], start,
        g(t["mse"]["median"]), g(t["mse"]["min"], 3), g(t["mse"]["max"], 3),
        "–" if ratio is None else g(100 * ratio, 3) + " %",
        g(d["tuned"]["metrics"]["mse"]), g(d["tuned"]["metrics"]["chattering"]),
        g(d["reference"]["metrics"]["chattering"]) if "reference" in d else "–",
        g(d["tuned"]["metrics"]["effort"]), g(d["reference"]["metrics"]["effort"]) if "reference" in d else "–",
        "yes" if d.get("feasible", True) else "**no**", d["evaluations"]))
