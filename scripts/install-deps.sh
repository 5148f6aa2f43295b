#!/usr/bin/env bash
# Install everything a fresh Debian 12 needs to build and test the project.
# Fast on reruns: apt is only touched when a package is missing.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive  # CI has no stdin: never prompt

packages=(
  # toolchain
  cmake g++ make pkgconf
  # ParaView 5.11 (its VTK 9.2, the GUI for the GUI test, pvpython/pvbatch)
  paraview paraview-dev python3-paraview
  # what ParaView's/VTK's CMake config find_package()s for the components we use
  python3-dev libdouble-conversion-dev libexpat1-dev liblzma-dev zlib1g-dev
  libopenmpi-dev openmpi-bin
  # the project's own dependencies
  libeigen3-dev libgtest-dev
  # gmsh's .msh in and out (IO/Gmsh: its C++ API), and the gmsh CLI that makes the test meshes
  libgmsh-dev gmsh
  # the benchmark (scripts/benchmarks/benchmark.sh): Google Benchmark and GNU time for peak memory
  libbenchmark-dev time
  # the paraview GUI test and quadsmooth compare's figures run under a virtual X server
  xvfb xauth
  # the GUI panel test reads the running GUI's widgets through PyQt5 (same Qt 5 as ParaView)
  python3-pyqt5
  # the plugin's GUI help pages (Plugin/CMakeLists.txt, XML_DOCUMENTATION): Qt's xmlpatterns,
  # Qt5Help's CMake files and qhelpgenerator; build tools only, the plugin links no Qt
  qtxmlpatterns5-dev-tools qttools5-dev qttools5-dev-tools
  # the sanitizer and fuzzing build (scripts/checks/sanitize.sh, scripts/checks/fuzz.sh): clang and its
  # ASan/UBSan/libFuzzer runtimes
  clang libclang-rt-14-dev
  # compare's figures: Pillow + numpy (palette PNGs, colour ranges), matplotlib (trade-off plot)
  python3-pil python3-numpy python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [[ "$status" == installed ]] || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=()
[[ $(id -u) -eq 0 ]] || sudo=(sudo)
"${sudo[@]}" apt-get update
"${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
