#!/usr/bin/env bash
# Per-step cost of two builds side by side: the main job (tutorials/singleTrack, first 10 of
# its 28 coupling steps) run by OLD (another checkout, built with its scripts/setup.sh) and by
# this checkout at the same time, one core each, so that the machine's other load falls on
# both alike. Prints slmFoam's user CPU per CFD step of each and their ratio, per round.
#   bash scripts/cost-side-by-side.sh OLD_CHECKOUT [ROUNDS]
# Needs the main job's powder bed in runs/singleTrack/DEM/bed (bash scripts/main.sh makes it).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
old=$(cd "${1:?usage: cost-side-by-side.sh OLD_CHECKOUT [ROUNDS]}" && pwd)
rounds=${2:-3}
source "$repo/scripts/env.sh"
bed="$repo/runs/singleTrack/DEM/bed"
[ -d "$bed" ] || { echo "no $bed: run bash scripts/main.sh first" >&2; exit 2; }
work=$(mktemp -d)
for r in $(seq 1 "$rounds"); do
  for which in old new; do
    c="$work/$which-$r"; cp -r "$repo/tutorials/singleTrack" "$c"; cp -r "$bed" "$c/DEM/"
    sed -i 's/^endTime .*/endTime         1e-4;/; s/^writeInterval .*/writeInterval   1e-4;/' "$c/CFD/system/controlDict"
  done
  SLM_FOAM="$old/build/bin/slmFoam" SLM_DEM="$old/target/release/slm-dem" \
    "$old/target/release/slm-couple" run "$work/old-$r" -q &
  "$repo/target/release/slm-couple" run "$work/new-$r" -q &
  wait
  python3 - "$work/old-$r/summary.json" "$work/new-$r/summary.json" "$r" <<'PY'
import json, sys
def per_step(f):
    st = json.load(open(f))["steps"]
    n = sum(s["cfd_sub_steps"] for s in st)
    return sum(s["cfd_cpu"] for s in st) / n, sum(s["cfd_wall"] for s in st) / n
(oc, ow), (nc, nw) = per_step(sys.argv[1]), per_step(sys.argv[2])
print(f"round {sys.argv[3]}: old {oc:.4f} s, new {nc:.4f} s CPU per CFD step; new/old CPU {nc/oc:.3f}, wall {nw/ow:.3f}")
PY
done
rm -rf "$work"
