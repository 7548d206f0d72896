#!/usr/bin/env bash
# Command 1 of the README: install what is missing, build, and run the main
# job on its embedded defaults: the paper's four-board study.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
exec build/service/snowdem run schema/examples/paper_study.json --out out/paper_study --bed-cache bed-cache
