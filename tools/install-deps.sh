#!/usr/bin/env bash
# Installs what activa needs from Debian 12 packages. Idempotent: installs only what is missing.
set -euo pipefail
pkgs=(
  build-essential cmake pkg-config
  libyaml-cpp-dev          # behaviour, scenario, motion and config files
  libeigen3-dev            # kinematics and camera geometry
  libopencv-imgproc-dev libopencv-imgcodecs-dev  # rendering, colour conversion, PNG replay frames
  liblua5.4-dev            # transition guards and modulation expressions
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libvalijson-dev  # JSON Schema validation of behaviour files
  libcli11-dev             # command line of build/activa
  libcpp-httplib-dev       # the Manager's HTTP server and the client of activa push / status
  clang libclang-rt-14-dev # the fuzz targets (fuzz/, tools/fuzz.sh): libFuzzer with ASan and UBSan
)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js bundles the Manager's web pages (esbuild) and runs their tests; any node >= 18 will do
# (one that came with its own npm is kept).
command -v npm >/dev/null || missing+=(nodejs npm)
if ((${#missing[@]})); then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The browser the Manager's web tests drive headless (Playwright downloads none). Where it
# cannot be installed, everything else still is, and tools/web-test.sh says it skips.
if ! command -v chromium >/dev/null; then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  { $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends chromium; } ||
    echo "install-deps: chromium could not be installed; the Manager's browser tests will be skipped" >&2
fi

# The Manager's web pages: esbuild, CodeMirror, dagre and Playwright from npm, as pinned in the
# lock file. No browser is downloaded: the tests use Debian's chromium.
web="$(dirname "$0")/manager/web"
if [ -f "$web/package-lock.json" ] && { [ ! -d "$web/node_modules" ] || [ "$web/package-lock.json" -nt "$web/node_modules/.package-lock.json" ]; }; then
  (cd "$web" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund)
fi

# The schema test runs ajv (strict) as editors do: the pinned ajv and yaml, if node is there
# (without it the test reports itself skipped). Again only when the lock file changed.
schema_dir="$(dirname "$0")/../tests/schema"
if command -v npm >/dev/null 2>&1 &&
   [ ! -f "$schema_dir/node_modules/.package-lock.json" -o "$schema_dir/package-lock.json" -nt "$schema_dir/node_modules/.package-lock.json" ]; then
  (cd "$schema_dir" && npm ci --no-audit --no-fund --loglevel=error)
fi
