#!/usr/bin/env bash
# Installs the Debian 12 packages snowdem needs, only those missing (idempotent).
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libsqlite3-dev sqlite3 libcpp-httplib-dev nlohmann-json3-dev libcli11-dev
  libpqxx-dev postgresql-15  # the PostgreSQL store; the server runs the store tests on it
  libosmesa6-dev libstb-dev libgtest-dev libbenchmark-dev
  gnuplot-nox ffmpeg curl
  chromium chromium-driver python3-selenium  # the page's real-browser test (ctest -L browser)
  clang libclang-rt-dev libomp-dev  # the sanitizer stage: ASan/UBSan/libFuzzer runtimes, OpenMP for clang
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
