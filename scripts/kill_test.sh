#!/usr/bin/env bash
# kill -9 acceptance test of the output files (README, "Output files"): builds the release
# binary, then kills `reproduce --out`, `transient --out` and `sweep --out` with SIGKILL at seeded
# random moments over an existing complete output, KILL_TRIALS times each (default 50), and
# checks after each kill that the output is the complete old one, the complete new one or
# absent, that a killed sweep's partial file completed with --resume equals an uninterrupted
# run byte for byte, and that later runs sweep up the temporaries the kills left.
#
#   scripts/kill_test.sh                       # 50 trials per command, seed 1
#   KILL_TRIALS=10 KILL_SEED=7 KILL_COMMANDS=sweep,transient scripts/kill_test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -p trackride-cli
export TRACKRIDE_BIN="$PWD/target/release/trackride"
export KILL_TRIALS="${KILL_TRIALS:-50}" KILL_SEED="${KILL_SEED:-1}"
export KILL_COMMANDS="${KILL_COMMANDS:-reproduce,transient,sweep}"
cargo test -p trackride-cli --test kill_test -- --ignored --nocapture
