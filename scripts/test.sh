#!/usr/bin/env bash
# The test command: set-up (idempotent), then the whole test suite, which runs the real
# solvers. Extra arguments go to cargo test (for example a test name filter).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$repo/scripts/setup.sh"
source "$repo/scripts/env.sh"
cd "$repo"
# One test at a time: each coupled run already uses both cores.
cargo test --release --workspace --no-fail-fast -- --test-threads=1 "$@"
