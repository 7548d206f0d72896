#!/usr/bin/env bash
# The README's first command: install what is missing, build, and run the main job
# on its embedded defaults: `snowdem serve` on 127.0.0.1:8080 with ./snowdem.db,
# the paper's four boards submitted over HTTP (four_boards.json: the first
# 0.6 s of the paper's run, where the bed tells the boards apart, on 4 beds,
# more until resolved), progress until it finishes, then the table and the
# comparisons (scripts/demo-service.sh). paper_study.json is the paper's own
# 1.2 s on one bed, every particle stepped.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
exec bash scripts/demo-service.sh build/service/snowdem schema/examples/four_boards.json
