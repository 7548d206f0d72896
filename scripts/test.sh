#!/usr/bin/env bash
# The README's second command: install what is missing, build, run the whole
# test suite (fast tests, then the paper's study, label `paper`).
# In CI (CI=true) or with SNOWDEM_SANITIZE_TESTS=1, once that suite passed:
# the sanitizer stage, scripts/test-sanitize.sh (the fast tests under ASan +
# UBSan and the fuzz smoke, in build-asan). Either failing fails the script;
# the closing lines are those of the last ctest that ran.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
(cd build && ctest --output-on-failure --timeout 3000)
if [ "${CI:-}" = true ] || [ "${SNOWDEM_SANITIZE_TESTS:-0}" = 1 ]; then
    exec bash scripts/test-sanitize.sh
fi
