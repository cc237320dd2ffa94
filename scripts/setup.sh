# Sourced by scripts/demo, scripts/test and scripts/bench: installs the Debian packages
# that are missing, then configures and builds a CMake preset (incrementally).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

base_packages=(cmake g++ ninja-build libeigen3-dev libpugixml-dev libfmt-dev doctest-dev libcli11-dev libbenchmark-dev libstb-dev
  libgif-dev pkg-config libdlib-dev libdlib-data libavformat-dev libavcodec-dev libswscale-dev ffmpeg)
# The Python module (built by the release preset where these are present) and its tests.
python_packages=(python3-dev python3-numpy pybind11-dev python3-pytest python3-matplotlib python3-venv
  python3-dask python3-distributed python3-tqdm)

ensure_packages() {
  local missing=() package
  for package in "$@"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
  done
  ((${#missing[@]} == 0)) && return 0
  echo "installing Debian packages: ${missing[*]}" >&2
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
}

# configure_preset PRESET [-DVAR=VALUE...]: with cache settings, the preset is (re)configured
# with them every time, so that a build folder made without them gets them too.
configure_preset() {
  local preset=$1
  shift
  if [ ! -f "build/$preset/build.ninja" ] || (($# > 0)); then
    cmake --preset "$preset" "$@" >&2
  fi
}

# build_preset PRESET [-DVAR=VALUE...]: configure_preset, then build everything.
build_preset() {
  configure_preset "$@"
  cmake --build --preset "$1" >&2
}
