#!/usr/bin/env bash
# The README's first command: install what is missing, build, and run the main job
# on its embedded defaults: `snowdem serve` on 127.0.0.1:8080 with ./snowdem.db,
# the paper's four-board study submitted over HTTP, progress until it finishes,
# then the side-by-side table (scripts/demo-service.sh). The study is
# paper_study_fast.json: the paper's, with the active region on (within about
# 2 % of full stepping, docs/validation.md); paper_study.json, full stepping,
# takes about 3x longer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
exec bash scripts/demo-service.sh build/service/snowdem schema/examples/paper_study_fast.json
