#!/usr/bin/env bash
# What tests/test_viewer.py needs: Debian chromium, and in a cache folder outside the repo the
# Foxglove Studio 1.48 web bundle, react 17 (its externals) and puppeteer-core (Node >= 18).
# Idempotent; re-running with everything present does nothing.
set -euo pipefail
cache="${CTO_VIEWER_CACHE:-$HOME/.cache/cto-viewer}"
packages=(@foxglove/studio-base@1.48.0 react@17.0.2 react-dom@17.0.2 puppeteer-core@24.43.1)

if ! command -v chromium >/dev/null; then
  sudo=$([ "$(id -u)" = 0 ] || echo sudo)
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q chromium
fi

mkdir -p "$cache"
cd "$cache"
if [ ! -f node_modules/@foxglove/studio-base/package.json ] || [ ! -f node_modules/puppeteer-core/package.json ]; then
  [ -f package.json ] || echo '{"private": true}' > package.json
  npm install --no-audit --no-fund --loglevel=error "${packages[@]}"
fi
echo "viewer cache: $cache"
