#!/usr/bin/env bash
# The main job: set-up (idempotent), then the default tutorial, run in runs/<name> (a copy,
# so tutorials/ stays clean), writing its results, summary and pictures there.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
tutorial=${1:-fallingParticles}
bash "$repo/scripts/setup.sh"
source "$repo/scripts/env.sh"
run="$repo/runs/$tutorial"
if [ -d "$run" ] && [ ! -f "$run/.slm-couple/manifest.json" ]; then
  echo "main: $run exists and was not made by slm-couple; move it away" >&2
  exit 2
fi
rm -rf "$run"
mkdir -p "$repo/runs"
cp -r "$repo/tutorials/$tutorial" "$run"
"$repo/target/release/slm-couple" run "$run"
echo "main: results in $run (summary.json, logs, time directories)"
