#!/usr/bin/env bash
# The main job: set-up (idempotent), then the default tutorial -- a coupled powder-bed
# single track (tutorials/singleTrack) -- in runs/<name> (a copy, so tutorials/ stays
# clean): make the powder bed, run the track, write results, summary.json and pictures/.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
tutorial=${1:-singleTrack}
bash "$repo/scripts/setup.sh"
source "$repo/scripts/env.sh"
run="$repo/runs/$tutorial"
if [ -d "$run" ] && [ ! -f "$run/.slm-couple/manifest.json" ] && [ ! -f "$run/.slm-couple/powder.json" ]; then
  echo "main: $run exists and was not made by slm-couple; move it away" >&2
  exit 2
fi
rm -rf "$run"
mkdir -p "$repo/runs"
cp -r "$repo/tutorials/$tutorial" "$run"
if [ -f "$run/DEM/in.liggghts_init" ]; then
  "$repo/target/release/slm-couple" powder "$run"
fi
"$repo/target/release/slm-couple" run "$run"
echo "main: results in $run (summary.json, pictures/, logs, time directories)"
