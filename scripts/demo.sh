#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs what is missing, builds the tools and runs the main job on the
# Loch Earn example plan: lint, render, compile, dry-run. Outputs go to out/.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh

build=${BIIMAPS_BUILD_DIR:-build/release}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBIIMAPS_BUILD_TESTS=OFF
cmake --build "$build" -j"$(nproc)" --target biimaps
biimaps="$build/cli/biimaps"
plan=plans/loch-earn.xml
mkdir -p out

set -x
"$biimaps" lint "$plan"
"$biimaps" render "$plan" -T svg -o out/loch-earn.svg
"$biimaps" compile "$plan" -o out/loch-earn.bpl
"$biimaps" sim out/loch-earn.bpl --system biimaps --vehicles 2 --comm 0.5 --seed 1 \
  --log out/loch-earn.log
