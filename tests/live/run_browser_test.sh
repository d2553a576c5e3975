#!/bin/sh
# Installs puppeteer-core from the committed lockfile (npm ci, needs the npm registry, once)
# and runs the browser test: run_browser_test.sh MINDGRAPH_BINARY SOURCE_DIR OUT_DIR
set -eu
here=$(cd "$(dirname "$0")/browser" && pwd)
if [ ! -f "$here/node_modules/puppeteer-core/package.json" ]; then
  (cd "$here" && npm ci --no-audit --no-fund --loglevel=error)
fi
exec node "$here/live_page.test.js" "$@"
