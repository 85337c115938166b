#!/usr/bin/env bash
# Builds the installed oneTBB version from Debian's source package with ThreadSanitizer
# and installs it under PREFIX (for scripts/sanitize.sh tsan). TSan sees only instrumented
# code; with Debian's uninstrumented libtbb it reports TBB's own work-stealing
# synchronisation as data races. Needs a deb-src entry for bookworm (added if missing:
# /etc/apt/sources.list.d/swerve-src.sources, when run as root) and cmake, ninja, g++.
set -euo pipefail
PREFIX=${1:?usage: scripts/build-tbb-tsan.sh PREFIX}
version=$(dpkg-query -W -f='${Version}' libtbb-dev)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if ! apt-get source --print-uris "onetbb=$version" >/dev/null 2>&1; then
  [ "$(id -u)" = 0 ] || { echo "build-tbb-tsan.sh: no deb-src entry for onetbb; add one or run as root" >&2; exit 1; }
  cat >/etc/apt/sources.list.d/swerve-src.sources <<'SRC'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg

Types: deb-src
URIs: http://deb.debian.org/debian-security
Suites: bookworm-security
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  apt-get update -qq
fi
(cd "$work" && apt-get source -qq "onetbb=$version" >/dev/null 2>&1)
src=$(find "$work" -maxdepth 1 -type d -name 'onetbb-*' | head -1)
cmake -S "$src" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBB_SANITIZE=thread \
  -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBB_STRICT=OFF -DTBBMALLOC_BUILD=OFF \
  -DCMAKE_INSTALL_PREFIX="$PREFIX" >/dev/null
cmake --build "$work/build" -j"${JOBS:-2}" >/dev/null
cmake --install "$work/build" >/dev/null
echo "oneTBB $version with TSan: $PREFIX"
