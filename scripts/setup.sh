#!/usr/bin/env bash
# Installs the Debian packages in scripts/deps.txt that are missing (the set for this Debian
# release, picked from /etc/os-release), then configures (once) and builds shadercheck into
# build/. Quick when nothing changed.
# Used by scripts/examples and scripts/test; not meant to be run on its own.
#   scripts/setup.sh --packages [build]   only print this system's package set (build: without
#                                         the test suite's tools), one a line; installs nothing
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

# The package set (a name in scripts/deps.txt) for this system. Prints why on stderr when it
# is a guess.
package_set() {
  if [ -n "${SHADERCHECK_DEPS_SET:-}" ]; then
    echo "$SHADERCHECK_DEPS_SET"
    return
  fi
  local ID="" ID_LIKE="" VERSION_ID="" VERSION_CODENAME="" PRETTY_NAME=""
  # shellcheck disable=SC1091
  [ -r /etc/os-release ] && . /etc/os-release
  local name=${PRETTY_NAME:-an unknown system}
  case " $ID $ID_LIKE " in
    *" debian "*) ;;
    *) echo ""; return ;;  # not Debian-based: nothing to install with
  esac
  case "$VERSION_CODENAME" in
    bookworm|trixie) echo "$VERSION_CODENAME"; return ;;
  esac
  # Ubuntu 24.04 (Gradescope's base image) ships what Debian 13 does, OSMesa included
  # (Mesa 24); later Ubuntus get sid's set.
  if [ "$ID" = ubuntu ] && [ "$VERSION_ID" = 24.04 ]; then
    echo trixie
    return
  fi
  if [ "$ID" != debian ]; then
    echo "shadercheck: $name is not a Debian release shadercheck knows; using the packages of Debian sid" \
         "(SHADERCHECK_DEPS_SET=bookworm, trixie or sid picks another set)" >&2
    echo sid
  elif [ -z "$VERSION_ID" ]; then
    echo sid  # testing and unstable have no VERSION_ID (sid's os-release names the next release)
  elif [ "${VERSION_ID%%.*}" -lt 12 ] 2>/dev/null; then
    echo "shadercheck: $name is older than Debian 12, which shadercheck does not support; trying the bookworm packages" >&2
    echo bookworm
  else
    echo "shadercheck: $name is newer than the Debian releases shadercheck knows; using the packages of Debian sid" >&2
    echo sid
  fi
}

# The packages of set $1: lines of scripts/deps.txt without sets, or naming $1. A set name
# that is not one of ours is an error, not a package silently left out.
packages_of() {
  local cut=''  # build only: the lines before the test tools' part
  [ "${2:-}" = build ] && cut='/^# Packaging and wiring/,$d'
  sed -e "$cut" scripts/deps.txt | sed -e 's/#.*//' | awk -v set="$1" '
    NF > 1 { for (i = 2; i <= NF; i++) if ($i !~ /^(bookworm|trixie|sid)$/) {
               printf "scripts/deps.txt:%d: unknown package set %s\n", NR, $i > "/dev/stderr"; bad = 1 } }
    NF == 1 { print $1 }
    NF > 1 { for (i = 2; i <= NF; i++) if ($i == set) { print $1; break } }
    END { exit bad }'
}

set_name=$(package_set)
if [ "${1:-}" = --packages ]; then
  [ -n "$set_name" ] || { echo "shadercheck: not a Debian-based system: no package set" >&2; exit 2; }
  packages_of "$set_name" "${2:-}"
  exit
fi
case "$set_name" in
  bookworm|trixie|sid) ;;
  "")
    echo "shadercheck: cannot install packages on this system (not Debian-based); install the equivalents" \
         "of scripts/deps.txt by hand. Trying to build with what is installed." >&2 ;;
  *) echo "shadercheck: SHADERCHECK_DEPS_SET=$set_name: use bookworm, trixie or sid" >&2; exit 2 ;;
esac

if [ -n "$set_name" ]; then
  wanted_list=$(packages_of "$set_name")
  mapfile -t wanted <<<"$wanted_list"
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
fi

# Mesa keeps its shader cache under the passwd home unless told; keep ours in the
# build tree so runs are reproducible and nothing leaks between checkouts.
export MESA_SHADER_CACHE_DIR="$root/build/mesa-shader-cache"
if [ ! -f build/build.ninja ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -Wno-dev >/dev/null
fi
cmake --build build -j"$(nproc)"
