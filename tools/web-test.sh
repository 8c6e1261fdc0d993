#!/usr/bin/env bash
# The Manager's browser tests (tools/manager/web/tests): bundles the pages into build/web and
# drives Debian's chromium headless against build/activa. Skips, saying why, only where no
# browser or no Node.js could be installed. Screenshots and traces go to build/web-test-results.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
web=tools/manager/web
chromium=${CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$chromium" ]; then
  echo "web tests SKIPPED: no browser at $chromium (apt-get install chromium; tools/install-deps.sh does it)"
  exit 0
fi
if ! command -v node >/dev/null; then
  echo "web tests SKIPPED: no Node.js (apt-get install nodejs npm; tools/install-deps.sh does it)"
  exit 0
fi
if [ ! -x build/activa ]; then
  echo "web tests: build/activa is missing; build first (cmake --build build)" >&2
  exit 1
fi
cd "$web"
if [ ! -d node_modules/@playwright/test ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund
fi
node build.mjs --outdir "$root/build/web"
CHROMIUM="$chromium" ACTIVA_BIN="$root/build/activa" ACTIVA_WEB_OUT="$root/build/web-test-results" \
  PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npx playwright test "$@"
