#!/usr/bin/env bash
# The full robustness suite (crates/trackride-cli/tests/robustness.rs): mutated vehicle files,
# terrain profiles and spectra, and extreme flag and --set values, ROBUSTNESS_CASES per family
# (default 2500: 10,000 runs in all); every run must exit 0 with finite results, 2 naming the
# field, flag, file or line, or 1 with a cause, within 60 s, leaving its inputs untouched.
# CI runs the first 100 per family (same seed).
#
#   scripts/robustness.sh                          # 4 x 2500 cases, seed 2026
#   ROBUSTNESS_CASES=500 ROBUSTNESS_SEED=7 scripts/robustness.sh
set -euo pipefail
cd "$(dirname "$0")/.."
export TRACKRIDE_ROBUSTNESS_CASES="${ROBUSTNESS_CASES:-2500}"
export TRACKRIDE_ROBUSTNESS_SEED="${ROBUSTNESS_SEED:-2026}"
cargo test -p trackride-cli --test robustness -- --nocapture
