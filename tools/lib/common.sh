# SPDX-License-Identifier: MIT
# Shared by tools/test, tools/demo and the other entry points. Source it; do not run it.
set -euo pipefail
FIXSHADE_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
JOBS="${JOBS:-$(nproc)}"

# Debian packages the project needs, by purpose.
FIXSHADE_HOST_PACKAGES=(cmake ninja-build g++ clang-format doctest-dev libstb-dev nlohmann-json3-dev
  libtinyobjloader-dev valgrind clang libclang-rt-14-dev libosmesa6-dev)
# The report page's browser test (tools/report-page-test): Debian's Chromium, driven by node.
FIXSHADE_BROWSER_PACKAGES=(chromium)
FIXSHADE_FIRMWARE_PACKAGES=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib
  qemu-system-arm arduino-builder arduino-core-avr)

# Install the Debian packages in "$@" that are missing (needs root or sudo).
ensure_packages() {
  local missing=()
  local p
  for p in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "== installing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -q >/dev/null
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null
}

# configure_build DIR [cmake args...]: configure once with Ninja, then build.
configure_build() {
  local dir="$1"
  shift
  if [ ! -f "$dir/build.ninja" ]; then
    cmake -S "$FIXSHADE_ROOT" -B "$dir" -G Ninja "$@" >/dev/null
  fi
  cmake --build "$dir" -j "$JOBS"
}

# help_text SCRIPT: the script's leading comment block, its documentation and Usage line (every
# tool answers --help with it).
help_text() {
  awk 'NR == 1 || /^# SPDX-License-Identifier/ { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$1"
}

# unknown_option TOOL ARG: the message and exit status (2) for an argument a tool does not take.
unknown_option() {
  echo "$1: unknown option '$2' (try --help)" >&2
  exit 2
}
