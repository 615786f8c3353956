#!/usr/bin/env python3
"""One table of the response to each risk over several `arena study risks --shared-fronts` outputs: a row per
study folder (its risks.json), the fronts monotone per risk, the mean number of distinct selections per sweep,
and the selected minimum clearance (wind) and duration (battery) at the first and last level.

    scripts/risk_response_table.py LABEL=DIR [LABEL=DIR ...]

docs/RESULTS.md ("Risk response of the selection", "On shared fronts") quotes its output. Python 3 standard library.
"""
import json
import os
import sys

RISKS = ["wind", "communication", "localization", "battery"]


def main(argv):
    if len(argv) < 2 or any("=" not in a for a in argv[1:]):
        print(__doc__, file=sys.stderr)
        return 2
    print("| study | selection | fronts | monotone: wind / comm. / loc. / battery | distinct selections: wind / comm. / "
          "loc. / battery | min clearance, wind 0 → 1 (m) | duration, battery 0 → 1 (s) |")
    print("|---|---|---|---|---|---|---|")
    for arg in argv[1:]:
        label, folder = arg.split("=", 1)
        path = os.path.join(folder, "risks.json")
        try:
            with open(path) as f:
                summary = json.load(f)
        except (OSError, ValueError) as e:
            print(f"{path}: {e}", file=sys.stderr)
            return 2
        response = summary["response"]
        monotone = " / ".join(f"{response[r]['monotone']}" for r in RISKS)
        distinct = " / ".join(f"{response[r]['distinct_selections']['mean']:.2f}" for r in RISKS)
        wind, battery = response["wind"], response["battery"]
        print(f"| {label} | {summary['selection']} | {summary['fronts']} | {monotone} | {distinct} "
              f"| {wind['first']:.2f} → {wind['last']:.2f} | {battery['first']:.2f} → {battery['last']:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
