#!/usr/bin/env bash
# The manual's figures, made by the package itself: the tool's report on shared meshes,
# photographed by headless Chromium. Usage: scripts/make_figures.sh [TOOL]
# (default TOOL: build/release/src/quad_domains; needs ../shared/data and chromium).
set -euo pipefail
cd "$(dirname "$0")/.."
tool="${1:-build/release/src/quad_domains}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for mesh in fertility_quad.off fandisk_quad.off; do
  name="${mesh%%_quad.*}"
  "$tool" simplify "../shared/data/quad/$mesh" -o "$work/$name" --report --quiet > /dev/null
  chromium --headless --no-sandbox --disable-gpu --use-angle=swiftshader --enable-unsafe-swiftshader \
    --hide-scrollbars --window-size=1400,640 --virtual-time-budget=10000 \
    --screenshot="doc/Quad_domains/fig/${name}_report.png" "file://$work/$name/report.html" 2> /dev/null
  echo "doc/Quad_domains/fig/${name}_report.png"
done
