#!/usr/bin/env bash
# One-step set-up on a fresh Debian 12 machine, as root:
#   bash setup.sh demo   installs what is missing, builds, meshes the built-in default case
#   bash setup.sh test   installs what is missing, builds, runs the test suite, then builds and
#                        runs it again under AddressSanitizer and UndefinedBehaviorSanitizer
set -euo pipefail
cd "$(dirname "$0")"

# Debian's FindOpenVDB asks for Boost.Iostreams, which libopenvdb-dev does not depend on.
packages=(cmake g++ make libeigen3-dev libpng-dev libboost-program-options-dev libgtest-dev
          libbenchmark-dev libopenvdb-dev libboost-iostreams-dev python3 python3-vtk9 gmsh)
# CGAL (GPL, header-only) is the tests' 3D Delaunay oracle and never part of cdfmesh itself.
if [ "${1:-}" = test ]; then packages+=(libcgal-dev); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
fi

jobs=$(nproc)
case "${1:-}" in
  demo)
    # The demo needs the command line tool only; the tests' oracle (CGAL) is not installed for it.
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCDF_BUILD_TESTS=OFF > /dev/null
    cmake --build build -j "$jobs" --target cdfmesh
    build/apps/cdfmesh case circle --out demo
    ;;
  test)
    # Unity builds (eight sources a compiler run) nearly halve both builds: most of a file's
    # compile time went to the headers and templates it shares with its neighbours.
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCDF_BUILD_TESTS=ON -DCMAKE_UNITY_BUILD=ON \
      > /dev/null
    cmake --build build -j "$jobs"
    (cd build && ctest -j "$jobs" --output-on-failure --no-tests=error)
    # The same suite with sanitizers and assertions; -O1 keeps it within a few minutes. Line
    # tables only (-g1): the reports keep file and line, and the compiler no longer tracks
    # variables, which took half its time under the sanitizers.
    cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g1 -O1" \
      -DCDF_SANITIZE=ON -DCDF_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=ON > /dev/null
    cmake --build build-sanitize -j "$jobs"
    (cd build-sanitize && ctest -j "$jobs" --output-on-failure --no-tests=error)
    ;;
  *)
    echo "usage: bash setup.sh demo|test" >&2
    exit 2
    ;;
esac
