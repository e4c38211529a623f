#!/usr/bin/env bash
# Set-up, then the main job: both models, both rheologies, on the default case (Group A,
# a = 0.6, Liang & He 2014), printing the cross-model runout table.
# Usage: bash scripts/run_default.sh [extra runout-run options, e.g. --quiet]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# No OMP_WAIT_POLICY: runout sizes its team to the free cores (doc/decisions/0031), and the
# default spin-then-sleep policy is then 27 % faster on a quiet machine than PASSIVE.
build/runout run cases/column_collapse/group_a/a0.6.toml --model both --rheology both --force "$@"
