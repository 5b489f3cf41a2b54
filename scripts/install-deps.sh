#!/usr/bin/env bash
# Installs the Debian packages esoc-lam needs, and any named as arguments
# (the benchmarks' peers, the RViz picture's), only those missing (a quick
# no-op when all are present). A name without an architecture means this
# machine's (an armhf library installed for the cross build does not count
# for the native build). Runs apt-get as root, or through sudo.
set -euo pipefail

native=$(dpkg --print-architecture)
installed() {
  local name=${1%%:*} arch=$native
  [[ $1 == *:* ]] && arch=${1#*:}
  dpkg-query -W -f='${Status} ${Architecture}\n' "$name" 2>/dev/null | grep -Eqx "install ok installed ($arch|all)"
}

packages=(cmake g++ make ocl-icd-opencl-dev opencl-headers opencl-clhpp-headers pocl-opencl-icd
          libeigen3-dev libgtest-dev libnanoflann-dev libpng-dev nlohmann-json3-dev
          liblzf-dev
          # rosbag2 recordings and the MCAP output (no ROS 2 library needed)
          libsqlite3-dev libyaml-cpp-dev libzstd-dev liblz4-dev libdeflate-dev pkg-config
          # ROS 1 for --bag and esoc_lam_node, and its tests (a master, rosbag play)
          ros-core libroscpp-dev librosbag-storage-dev libsensor-msgs-dev libnav-msgs-dev libtf2-ros-dev
          libdiagnostic-msgs-dev libstd-srvs-dev python3-sensor-msgs python3-nav-msgs python3-std-srvs
          python3-diagnostic-msgs
          # rosbag_storage's decompressors, which the bag check calls too
          libbz2-dev libroslz4-dev
          "$@")
missing=()
for p in "${packages[@]}"; do
  installed "$p" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "installing: ${missing[*]}"
as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
