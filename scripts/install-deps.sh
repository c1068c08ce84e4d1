#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the Debian packages biimaps needs, only those that are missing.
# Idempotent: a second run installs nothing and does not touch the network.
set -euo pipefail

PACKAGES="build-essential libtomlplusplus-dev cmake ninja-build pkg-config git clang clang-14 libclang-rt-14-dev clang-format clang-tidy libxerces-c-dev libtinyxml2-dev libcli11-dev libfmt-dev libgraphviz-dev graphviz nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev libxml2-utils python3 python3-jsonschema librsvg2-bin slurm-wlm munge parallel neovim libsodium-dev libxxhash-dev man-db groff-base zsh fish libgeographiclib-dev geographiclib-tools gdal-bin librsvg2-dev chromium"

# Optional groups: --bench adds what scripts/bench.sh uses.
for arg in "$@"; do
  case "$arg" in
    --bench) PACKAGES="$PACKAGES hyperfine time xz-utils zstd gzip" ;;
    *) echo "install-deps: unknown option $arg" >&2; exit 2 ;;
  esac
done

missing=()
for pkg in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all $(echo $PACKAGES | wc -w) packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
# Graphviz plugins are found through config6a, which the package's install
# script writes; regenerate it in case it is missing.
if command -v dot >/dev/null 2>&1; then $SUDO dot -c || true; fi
