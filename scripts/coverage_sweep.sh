#!/usr/bin/env bash
# The coverage measurement of docs/RESULTS.md (shared fronts, base (0.25, 0.5, 0.25)) with planner overrides,
# against the benchmark runs kept in docs/data/benchmarks/SCENARIO.jsonl: what a change to the plans' budget or
# δ_rope does to the coverage, without rerunning the benchmarks (about 15-90 s per scenario at the paper's budget,
# one core).
#
#   scripts/coverage_sweep.sh ARENA OUT SCENARIO [arena study risks options...]
#   e.g. scripts/coverage_sweep.sh build/arena out/g3000 env7 --generations 3000
#
# EXTRA_BENCHMARKS (optional): more benchmark runs (JSON lines of `arena study benchmark`, space-separated files,
# e.g. docs/data/benchmarks/extra-time-energy/SCENARIO.jsonl) to merge with the kept ones, their keys prefixed
# extra1/, extra2/, ...; rerun with the same OUT, the sweep's plans are kept (--resume) and only the analysis
# changes.
#
# SELECTION (optional, default paper, the rule of RESULTS.md's coverage figures): --selection of the sweep;
# OUT's runs are kept only for the same selection (`arena study risks --resume` refuses the other).
#
# SCENARIO is powerline or envN. Writes OUT/SCENARIO/bench (the merged benchmarks; in.jsonl their input),
# OUT/SCENARIO/risks.md and risks.json (the sweep: 132 fronts, each voted at the 44 risk levels), time.txt
# (appended) and study.log (the files it wrote); prints the coverage table.
set -euo pipefail
[ $# -ge 3 ] || { sed -n 2,20p "$0" >&2; exit 2; }
A=$1; OUT=$2; name=$3; shift 3
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
if [ "$name" = powerline ]; then S=$ROOT/examples/powerline.yaml; else S=$ROOT/examples/$name/scenario.yaml; fi
[ -f "$S" ] || { echo "coverage_sweep.sh: no scenario $S" >&2; exit 2; }
R=$OUT/$name; C=$R/bench
mkdir -p "$C"
# The kept runs (their keys already prefixed set1/ ... set4/, docs/data/README.md).
K=$ROOT/docs/data/benchmarks/$name.jsonl
[ -f "$K" ] || { echo "coverage_sweep.sh: no kept benchmark runs $K" >&2; exit 2; }
cp "$K" "$C/in.jsonl"
i=0
for extra in ${EXTRA_BENCHMARKS:-}; do
  i=$((i + 1))
  python3 -c 'import json,sys
for l in open(sys.argv[2]): d = json.loads(l); d["key"] = sys.argv[1] + "/" + d["key"]; print(json.dumps(d))' \
    "extra$i" "$extra" >> "$C/in.jsonl"
done
"$A" study merge "$C/in.jsonl" --out "$C" > /dev/null
/usr/bin/time -a -f "%U user %S sys %e wall" -o "$R/time.txt" "$A" study risks "$S" --runs 132 --shared-fronts \
  --threads 1 --base time=0.25,safety=0.5,energy=0.25 --selection "${SELECTION:-paper}" \
  --benchmarks "$C/runs.jsonl" --out "$R" --resume -q "$@" \
  > "$R/study.log"
sed -n '/| metric of the selected trajectory/,/^$/p' "$R/risks.md"
