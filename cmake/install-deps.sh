#!/usr/bin/env bash
# Installs, with apt-get, the Debian bookworm packages spectrace needs to build, test and run,
# skipping those already installed. Run as root (or with sudo available).
set -euo pipefail

packages=(
  # toolchain
  g++ cmake make pkg-config
  # OpenCL: PoCL's CPU device, the ICD loader, C headers and C++ bindings, a device lister
  pocl-opencl-icd ocl-icd-libopencl1 ocl-icd-opencl-dev opencl-c-headers opencl-clhpp-headers clinfo
  # image and colour (OIIO's CMake config needs its tools package)
  libopenimageio-dev openimageio-tools libopencolorio-dev opencolorio-tools liblcms2-dev zlib1g-dev
  # C++ libraries
  libcli11-dev nlohmann-json3-dev libfmt-dev libtinyobjloader-dev
  # tests and benchmarks (Slurm and munge: the split-render test on a loopback cluster)
  libgtest-dev libgmock-dev libbenchmark-dev slurm-wlm munge
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
