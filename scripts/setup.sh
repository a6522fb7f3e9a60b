#!/usr/bin/env bash
# Installs the Debian 12 packages CogDDN Studio needs. Idempotent: a no-op when all are present.
#   setup.sh          everything: the programs, the studio, the test suite and its browser
#   setup.sh --main   only what the headless `cogddn` program needs (the main job's first start)
set -euo pipefail

main_packages=(
  build-essential cmake pkg-config ninja-build
  libosmesa6-dev libgl-dev
  libopencv-dev libeigen3-dev
  libcpp-httplib-dev nlohmann-json3-dev libsqlite3-dev
  libmeshoptimizer-dev libtinyobjloader-dev wordnet-dev wordnet-base sweethome3d-furniture
  libzip-dev zlib1g-dev libcli11-dev libspdlog-dev libfmt-dev
)
# The desktop studio, the test suite (GoogleTest, Google Benchmark, the browser test, the
# studio's screenshot test and its mouse test, which xdotool drives; the Python client's
# offline install; a single-node Slurm for the sharded-evaluation test) and the formatting check.
test_packages=(
  libgtest-dev libgmock-dev libbenchmark-dev
  libimgui-dev libglfw3-dev
  xvfb xauth xdotool chromium nodejs clang-format-14 python3-venv python3-wheel
  slurm-wlm munge libtorch-dev
)

only_main=0
[ "${1:-}" = "--main" ] && only_main=1
packages=("${main_packages[@]}")
[ "$only_main" -eq 0 ] && packages+=("${test_packages[@]}")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# npm may come from outside Debian (it does on the CI image); only ask apt when it is absent.
[ "$only_main" -eq 0 ] && { command -v npm >/dev/null 2>&1 || missing+=(npm); }

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[ "$only_main" -eq 1 ] && exit 0

# Browser tests drive Debian's chromium through playwright-core (never a downloaded browser).
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# npm ci installs exactly what package-lock.json names; node_modules is never committed.
if [ -f "$here/tests/web/package.json" ] && [ ! -f "$here/tests/web/node_modules/playwright-core/package.json" ]; then
  echo "setup: installing playwright-core in tests/web"
  if [ -f "$here/tests/web/package-lock.json" ]; then
    (cd "$here/tests/web" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error)
  else
    (cd "$here/tests/web" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm install --no-audit --no-fund --loglevel=error)
  fi
fi
