#!/usr/bin/env bash
# Installs what the viewer and its tests need on a fresh Debian machine, idempotently:
#   - Debian nodejs + npm, only when `node`/`npm` are missing;
#   - `npm ci` in viewer/ when node_modules is missing or package-lock.json changed since the
#     last install (a stamp in node_modules records the lockfile's hash);
#   - Debian chromium (/usr/bin/chromium) and a font, only when chromium is missing
#     (skipped with --no-browser: building pages needs no browser).
# Then builds the bundle (viewer/dist/viewer.js). Safe to run again; does nothing when all is there.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
browser=1
for arg in "$@"; do
  case "$arg" in
    --no-browser) browser=0 ;;
    *) echo "viewer/setup.sh: unknown argument $arg (allowed: --no-browser)" >&2; exit 2 ;;
  esac
done

if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi
apt_updated=0
apt_install() {
  if [ "$apt_updated" -eq 0 ]; then
    "${sudo[@]}" apt-get update -qq
    apt_updated=1
  fi
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "$@"
}

if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  echo "viewer/setup.sh: installing Debian nodejs and npm"
  apt_install nodejs npm
fi

stamp="$here/node_modules/.stamas-lock.sha256"
want="$(sha256sum "$here/package-lock.json" | cut -d' ' -f1)"
if [ ! -d "$here/node_modules" ] || [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
  echo "viewer/setup.sh: npm ci"
  (cd "$here" && npm ci --no-audit --no-fund --loglevel=error)
  echo "$want" > "$stamp"
fi

if [ "$browser" -eq 1 ] && [ ! -x /usr/bin/chromium ]; then
  echo "viewer/setup.sh: installing Debian chromium"
  apt_install chromium fonts-liberation
fi

(cd "$here" && npm run --silent build)
