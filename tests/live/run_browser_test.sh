#!/bin/sh
# Installs puppeteer-core from the committed lockfile (npm ci, needs the npm registry, once)
# and runs a browser test: run_browser_test.sh MINDGRAPH_BINARY SOURCE_DIR OUT_DIR [SCRIPT]
# (SCRIPT: a file of tests/live/browser, live_page.test.js by default)
set -eu
here=$(cd "$(dirname "$0")/browser" && pwd)
if [ ! -f "$here/node_modules/puppeteer-core/package.json" ]; then
  (cd "$here" && npm ci --no-audit --no-fund --loglevel=error)
fi
script=${4:-live_page.test.js}
exec node "$here/$script" "$1" "$2" "$3"
