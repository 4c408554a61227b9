#!/usr/bin/env bash
# The test command: set-up (idempotent), then the whole test suite, which runs the real
# solvers. Extra arguments go to cargo test (for example a test name filter); with them the
# tests run one at a time, as listed.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$repo/scripts/setup.sh"
source "$repo/scripts/env.sh"
cd "$repo"
if [ $# -gt 0 ]; then
    exec cargo test --release --workspace --no-fail-fast -- --test-threads=1 "$@"
fi
# Most tests keep one core busy (a serial slmFoam, or slmFoam and slm-dem taking turns), so
# they run two at a time. The tests named in tests/run-alone.txt keep both cores busy (two
# CFD ranks) and run one at a time after the others; beside another
# test their ranks would wait for each other's time slices (docs/foundation.md, "The test
# suite's time").
mapfile -t alone < <(sed 's/#.*//' tests/run-alone.txt | awk 'NF { print $1 }')
skip=()
for t in "${alone[@]}"; do skip+=(--skip "$t"); done
rc=0
# the layout of rustfmt.toml; a toolchain without rustfmt skips the check and says so
if cargo fmt --version >/dev/null 2>&1; then
    cargo fmt --check >/dev/null || { echo "test.sh: cargo fmt --check: files differ from rustfmt.toml's layout (run cargo fmt)"; rc=1; }
else
    echo "test.sh: rustfmt is not installed; the layout check is skipped"
fi
echo "test.sh: the tests that keep one core busy, two at a time"
cargo test --release --workspace --no-fail-fast -- --test-threads=2 --exact "${skip[@]}" || rc=$?
if [ ${#alone[@]} -gt 0 ]; then
    echo "test.sh: the ${#alone[@]} tests of tests/run-alone.txt, one at a time"
    cargo test --release --workspace --no-fail-fast -- --test-threads=1 --exact "${alone[@]}" || rc=$?
fi
exit $rc
