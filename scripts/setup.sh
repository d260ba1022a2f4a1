#!/usr/bin/env bash
# pfdrive set-up on Debian 12: installs what is missing, builds, then runs the default scenario or the tests.
#
#   scripts/setup.sh run     # install + build + `pfdrive run` on the embedded default scenario
#   scripts/setup.sh test    # install + build + the whole test suite (ctest)
#   scripts/setup.sh build   # install + build only
#   scripts/setup.sh sanitize  # install + build with ASan and UBSan in build-asan/ + the suite but its long tests
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
action="${1:-build}"
build_dir="${PFDRIVE_BUILD_DIR:-build}"
jobs="$(nproc)"

packages=(
  cmake g++ make pkg-config
  sumo sumo-tools
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  coinor-libipopt-dev libeigen3-dev libxsimd-dev
  libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  libblas3 liblapack3  # the NMPC's BLAS and LAPACK, the same on every machine (src/CMakeLists.txt)
  libgtest-dev libbenchmark-dev python3-matplotlib
  xvfb xauth
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then sudo=sudo; else sudo=; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"

if [[ "$action" == sanitize ]]; then
  build_dir="${PFDRIVE_ASAN_BUILD_DIR:-build-asan}"
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPFDRIVE_SANITIZE=ON -DPFDRIVE_BUILD_BENCHMARKS=OFF >/dev/null
else
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build_dir" -j "$jobs"

case "$action" in
  build) ;;
  run) shift || true; "$build_dir/pfdrive" run "$@" ;;
  test) ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" ;;
  # The sanitized suite leaves out the tests labelled long (tests/long_tests.cmake): minutes of driving
  # each, whose code the shorter runs already take through the sanitizers.
  sanitize) ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" -LE long ;;
  *) echo "usage: scripts/setup.sh [build|run|test|sanitize]" >&2; exit 2 ;;
esac
