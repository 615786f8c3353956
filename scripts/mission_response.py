#!/usr/bin/env python3
"""The risk response in flight: `arena mission` on the example with the four example telemetry files, under
each selection rule and seed, and the table docs/RESULTS.md quotes ("Risk response of the selection", "In flight").

    scripts/mission_response.py ARENA [--scenario examples/powerline.yaml] [--seeds 1,2,3] [--selections arena,paper]
                                      [--base time=0.25,safety=0.5,energy=0.25] [--out DIR]

For each run: the flown duration, energy and clearance (mission.json summary) and, over the replans after the
first plan, the median spread of the fronts (largest - smallest minimum clearance and duration). The criteria:
under wind_rising and gps_degradation the flown minimum clearance is at least the calm flight's, under
battery_draining the flown duration at most the calm flight's (same rule, same seed). Python 3 standard library.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

TELEMETRY = ["calm", "wind_rising", "gps_degradation", "battery_draining"]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("arena", help="the arena executable")
    parser.add_argument("--scenario", default="examples/powerline.yaml")
    parser.add_argument("--telemetry-dir", default="examples/telemetry")
    parser.add_argument("--seeds", default="1", help="comma-separated seeds")
    parser.add_argument("--selections", default="arena,paper")
    parser.add_argument("--base", default="", help="base coefficients of every vote (default: the scenario's)")
    parser.add_argument("--out", default="out-mission-response")
    args = parser.parse_args()
    seeds = [int(s) for s in args.seeds.split(",") if s]
    rows, failures = [], 0
    print("| selection | seed | telemetry | duration (s) | energy (kJ) | min clearance (m) | mean clearance (m) "
          "| median front spread: clearance (m) / duration (s) | criterion |")
    print("|---|---|---|---|---|---|---|---|---|")
    for selection in args.selections.split(","):
        for seed in seeds:
            summary = {}
            for name in TELEMETRY:
                out = os.path.join(args.out, f"{selection}-seed{seed}-{name}")
                subprocess.run([args.arena, "mission", args.scenario, "--telemetry",
                                os.path.join(args.telemetry_dir, name + ".csv"), "--selection", selection,
                                "--seed", str(seed), "--no-report", "--quiet", "--out", out]
                               + (["--base", args.base] if args.base else []),
                               check=True, stdout=subprocess.DEVNULL)
                with open(os.path.join(out, "mission.json")) as f:
                    mission = json.load(f)
                s = mission["summary"]
                replans = [r for r in mission["replans"][1:] if r.get("adopted")]
                spread_c = statistics.median([r["front_spread"]["min_clearance_m"][1] - r["front_spread"]["min_clearance_m"][0]
                                              for r in replans]) if replans else float("nan")
                spread_t = statistics.median([r["front_spread"]["duration_s"][1] - r["front_spread"]["duration_s"][0]
                                              for r in replans]) if replans else float("nan")
                summary[name] = s
                if name == "calm":
                    verdict = "(reference)"
                elif name == "battery_draining":
                    ok = s["duration_s"] <= summary["calm"]["duration_s"]
                    verdict = ("met" if ok else "missed") + f": {s['duration_s']:.2f} <= {summary['calm']['duration_s']:.2f} s"
                else:
                    ok = s["min_clearance_m"] >= summary["calm"]["min_clearance_m"]
                    verdict = ("met" if ok else "missed") + f": {s['min_clearance_m']:.2f} >= {summary['calm']['min_clearance_m']:.2f} m"
                if name != "calm" and not ok:
                    failures += 1
                print(f"| {selection} | {seed} | {name} | {s['duration_s']:.2f} | {s['energy_J'] / 1000:.1f} "
                      f"| {s['min_clearance_m']:.2f} | {s['mean_clearance_m']:.2f} | {spread_c:.2f} / {spread_t:.2f} | {verdict} |")
    print(f"\ncriteria missed: {failures} of {3 * len(seeds) * len(args.selections.split(','))}"
          + (f" (base {args.base})" if args.base else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
