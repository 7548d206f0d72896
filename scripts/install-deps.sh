#!/usr/bin/env bash
# Installs the Debian 12 packages snowdem needs, only those missing (idempotent).
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libsqlite3-dev sqlite3 libcpp-httplib-dev nlohmann-json3-dev libcli11-dev
  libpqxx-dev postgresql-15  # the PostgreSQL store; the server runs the store tests on it
  libosmesa6-dev libstb-dev libgtest-dev libbenchmark-dev
  zlib1g-dev  # the frames' PNG encoder
  libwebp-dev  # tests/bench/frame_storage measures WebP lossless beside PNG
  gnuplot-nox ffmpeg curl
  lammps  # the independent code: tests/bench/lammps_compare.sh, penetration_lammps.py
  chromium chromium-driver python3-selenium  # the page's real-browser test (ctest -L browser)
  clang libclang-rt-dev libomp-dev  # the sanitizer stage: ASan/UBSan/libFuzzer runtimes, OpenMP for clang
)
# npm for the API tests' OpenAPI linter (below); Debian's when the machine has none
command -v npm >/dev/null || packages+=(npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# Spectral, the OpenAPI linter of the API tests, from npm at the versions
# tests/openapi/package-lock.json pins (configure leaves its test out without it)
openapi="$(cd "$(dirname "$0")/.." && pwd)/tests/openapi"
if [ ! -x "$openapi/node_modules/.bin/spectral" ]; then
  npm ci --prefix "$openapi" --no-audit --no-fund --loglevel=error ||
    echo "install-deps: npm ci failed; the Spectral test is left out" >&2
fi
