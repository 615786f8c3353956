#!/usr/bin/env bash
# Random queries on nine generated scenes the planner was never tuned on, every result re-checked from its JSON
# alone (bench/soak_random_queries, as `arena check` does): power-line corridors and construction sites at voxel
# sizes 0.25, 0.5, 0.75 and 1 m, robot radii 0.3-1 m, with trees, terrain, line angles, double circuits, cranes,
# fences and scaffolding. Exits 1 if any plan failed a check (results of those kept in OUT/failed).
#
# usage: scripts/soak_generated_scenes.sh BUILD_DIR OUT [QUERIES [SEED]]
#   e.g. scripts/soak_generated_scenes.sh build-release /tmp/soak 6 1111   (54 plans, about 3 minutes)
set -euo pipefail
build=${1:?usage: $0 BUILD_DIR OUT [QUERIES [SEED]]}
out=${2:?usage: $0 BUILD_DIR OUT [QUERIES [SEED]]}
queries=${3:-6}
seed=${4:-1111}
arena="$build/arena"
mkdir -p "$out"
scene() {  # KIND NAME OPTIONS...
  local kind=$1 name=$2
  shift 2
  "$arena" scenario "$kind" --out "$out/$name" "$@" > /dev/null
  echo "$out/$name/scenario.yaml"
}
scenarios=(
  "$(scene powerline pl1 --seed 101 --resolution 0.25 --robot-radius 0.3 --circuits 2 --ground-wire --trees 6 --terrain 2 --turn 15)"
  "$(scene powerline pl2 --seed 102 --resolution 1.0 --robot-radius 1.0 --spans 3 --sag 6 --trees 3 --jitter 0.3)"
  "$(scene powerline pl3 --seed 103 --resolution 0.5 --robot-radius 0.4 --spans 1 --span-length 40 --zone-grouping span --terrain 4)"
  "$(scene powerline pl4 --seed 104 --resolution 0.25 --robot-radius 0.5 --spans 2 --turn 25 --trees 8 --terrain 3 --ground-wire)"
  "$(scene powerline pl5 --seed 105 --resolution 0.75 --robot-radius 0.6 --circuits 2 --spans 3 --span-length 45 --sag 5 --zone-grouping span)"
  "$(scene construction cs1 --seed 201 --resolution 0.25 --robot-radius 0.3 --crane --fence --scaffolds 3)"
  "$(scene construction cs2 --seed 202 --resolution 1.0 --robot-radius 0.8 --buildings 6 --storeys 8 --crane)"
  "$(scene construction cs3 --seed 203 --resolution 0.5 --robot-radius 0.5 --site-length 60 --site-width 50 --buildings 2 --stacks 10 --fence)"
  "$(scene construction cs4 --seed 204 --resolution 0.25 --robot-radius 0.4 --crane --crane-height 25 --jib-length 30 --scaffolds 4 --stacks 8)"
)
exec "$build/bench/soak_random_queries" --queries "$queries" --seed "$seed" --clearance 0.3 --random-speeds \
  --keep "$out/failed" "${scenarios[@]}"
