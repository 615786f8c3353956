#!/usr/bin/env python3
"""Risk sweeps with independent plans per level against sweeps on shared fronts (scripts/risk_campaign.sh).

    python3 scripts/compare_risk_modes.py RESULTS_DIR [SCENARIO...]

For each scenario folder under RESULTS_DIR (default: every one holding both risks/ and risks-shared/), prints
a markdown table: coverage (span ratio) of each metric's benchmark range by the selected trajectories, the
best selected F_Time and F_Energy gaps to the benchmarks, and the mean change of each metric from level 0 to
level 1 per risk (the curves' ends), for both modes, and both again with the campaign's BASE coefficients where present.
"""
import json
import os
import sys

METRICS = [("mean_clearance_m", "distance"), ("duration_s", "duration"), ("energy_J", "energy")]


def load_runs(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def best_gaps(runs, benchmarks):
    """Best selected F_Time and F_Energy over the sweep, in percent above the benchmark."""
    out = []
    for objective in ("time", "energy"):
        b = benchmarks["objectives"][objective]["value"]
        best = min(r["front"][r["selected"]][r["front_columns"].index(objective)]
                   for r in runs if r.get("selected", -1) >= 0 and r["front"])
        out.append(100.0 * (best - b) / abs(b))
    return out


def ends(summary):
    """Per risk, the relative change of each metric's mean from level 0 to level 1 (percent of level 0)."""
    out = {}
    for curve in summary["curves"]:
        changes = []
        for key, _ in METRICS:
            values = curve["selected_mean"][key]
            changes.append(100.0 * (values[-1] - values[0]) / values[0] if values[0] else float("nan"))
        out[curve["risk"]] = changes
    return out


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    root = sys.argv[1]
    names = sys.argv[2:] or sorted(d for d in os.listdir(root)
                                   if os.path.isdir(os.path.join(root, d, "risks-shared")))
    print("| scenario | mode | plans / votes | coverage (span ratio): distance | duration | energy "
          "| best selected gap: time / energy |")
    print("|---|---|---|---|---|---|---|")
    trends = []
    for name in names:
        for mode in ("risks", "risks-shared", "risks-base", "risks-shared-base"):
            folder = os.path.join(root, name, mode)
            path = os.path.join(folder, "risks.json")
            if not os.path.exists(path):
                continue
            s = json.load(open(path))
            runs = load_runs(os.path.join(folder, "runs.jsonl"))
            cells = []
            for key, _ in METRICS:
                m = s["metrics"][key]
                cells.append("%.1f %% (%.1f %%)" % (m["coverage_percent"], m["span_ratio_percent"]))
            gaps = best_gaps(runs, s["benchmarks"])
            label = {"risks": "independent", "risks-shared": "shared fronts", "risks-base": "independent, base",
                     "risks-shared-base": "shared fronts, base"}[mode]
            print("| %s | %s | %d / %d | %s | %.2f / %.2f %% |" % (name, label, s["fronts"], s["runs"],
                                                                     " | ".join(cells), gaps[0], gaps[1]))
            trends.append((name, label, ends(s)))
    print()
    print("| scenario | mode | level 0 → 1, per risk: distance / duration / energy |")
    print("|---|---|---|")
    for name, label, per_risk in trends:
        cells = ["%s %+.1f / %+.1f / %+.1f %%" % (risk, *c) for risk, c in per_risk.items()]
        print("| %s | %s | %s |" % (name, label, "; ".join(cells)))


if __name__ == "__main__":
    main()
