#!/usr/bin/env bash
# Takes a fresh Debian bookworm machine to a working fictel build: installs every dependency from
# Debian packages, then configures and builds. Idempotent: a second run only rebuilds what changed.
#   scripts/setup.sh            install + build (Release) into ./build
#   BUILD_DIR=... scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config clang-format
  libeigen3-dev libmujoco-dev libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev
  nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev libalglib-dev gnuplot-nox
  dpkg-dev file  # cpack -G DEB: dpkg-shlibdeps finds the package's library dependencies
  clang libclang-rt-14-dev  # the libFuzzer targets (scripts/fuzz_smoke.sh): Clang and libFuzzer
  libegl-dev libegl-mesa0 libgl1-mesa-dri libgbm1  # headless snapshots: EGL, Mesa's software GL
  cyclonedds-dev cyclonedds-tools  # the link between two hosts (src/net): DDS and its idlc
  iproute2  # the two-host test: network namespaces joined by a veth pair
  openssl  # scripts/make_test_security.sh: the test PKI of DDS Security
  libboost-dev  # the console's web server (Boost.Asio and Beast, header-only)
  libspnav-dev  # the console's 3Dconnexion space mouse (through the spacenavd daemon)
  chromium-headless-shell  # the console's browser tests (Playwright drives it; WebGL in software)
)
# The console page is bundled with npm's packages (web/package-lock.json): Node.js and npm from
# Debian unless the machine already has them (its own Node.js ships npm, and Debian's npm package
# would conflict with it).
command -v node >/dev/null 2>&1 || PACKAGES+=(nodejs)
command -v npm >/dev/null 2>&1 || PACKAGES+=(npm)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# three.js, esbuild and playwright-core, as the lock file pins them (only when it changed).
if [ ! -f web/node_modules/.package-lock.json ] ||
   [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
  echo "setup: installing the console page's npm packages (web/)"
  (cd web && npm ci --no-audit --no-fund --loglevel=error)
fi

BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFICTEL_WERROR=ON
cmake --build "$BUILD_DIR" --parallel "$(nproc)"
echo "setup: build ready in $BUILD_DIR (binary: $BUILD_DIR/fictel)"
