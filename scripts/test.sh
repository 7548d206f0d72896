#!/usr/bin/env bash
# Command 2 of the README: install what is missing, build, run the whole
# test suite (fast tests, then the paper's study, label `paper`).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
cd build
ctest --output-on-failure --timeout 3000
