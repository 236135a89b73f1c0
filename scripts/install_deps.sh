#!/usr/bin/env bash
# Installs the Debian 12 packages the build needs, if any is missing:
# with apt-get as root, through sudo otherwise, or stops saying what to install. Arguments are
# more packages (`make fuzz` adds clang's).
set -eu
packages="cmake g++ make libcgal-dev libeigen3-dev libboost-graph-dev libgtest-dev doxygen $*"
missing=""
for p in $packages; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done
# npm fetches three.js for the tool's report; any npm will do (Node.js's own, or Debian's).
command -v npm >/dev/null 2>&1 || missing="$missing npm"
[ -z "$missing" ] && exit 0
echo "Installing:$missing"
if [ "$(id -u)" = 0 ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $missing
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
  sudo apt-get update -qq
  sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $missing
else
  echo "error: missing packages:$missing" >&2
  echo "install them with: sudo apt-get install$missing" >&2
  exit 1
fi
