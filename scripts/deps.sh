#!/bin/sh
# Installs the Debian packages listed in debian-packages.txt that are missing.
# One apt-get update, then apt-get install --no-install-recommends; nothing when all are present.
set -eu
list="$(dirname "$0")/../debian-packages.txt"
wanted=$(grep -v '^[[:space:]]*#' "$list" | grep -v '^[[:space:]]*$')
missing=""
for p in $wanted; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -z "$missing" ]; then
  echo "deps: all $(echo $wanted | wc -w) Debian packages present"
  exit 0
fi
echo "deps: installing$missing"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if ! command -v sudo >/dev/null; then
    echo "deps: not root and no sudo: install them as root, then run make again:" >&2
    echo "  apt-get install --no-install-recommends$missing" >&2
    exit 1
  fi
  SUDO=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends $missing
