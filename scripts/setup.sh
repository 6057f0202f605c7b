#!/usr/bin/env bash
# Installs the Debian packages in scripts/deps.txt that are missing, then
# configures (once) and builds shadercheck into build/. Quick when nothing changed.
# Used by scripts/examples and scripts/test; not meant to be run on its own.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

mapfile -t wanted < <(grep -v -e '^#' -e '^$' scripts/deps.txt)
missing=()
for p in "${wanted[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  cmd="apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "shadercheck: missing Debian packages: ${missing[*]}" >&2
    echo "run this as root, then run this script again:" >&2
    echo "  sudo sh -c '$cmd'" >&2
    exit 2
  fi
  echo "shadercheck: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# Mesa keeps its shader cache under the passwd home unless told; keep ours in the
# build tree so runs are reproducible and nothing leaks between checkouts.
export MESA_SHADER_CACHE_DIR="$root/build/mesa-shader-cache"
if [ ! -f build/build.ninja ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -Wno-dev >/dev/null
fi
cmake --build build -j"$(nproc)"
