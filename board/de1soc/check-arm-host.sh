#!/usr/bin/env bash
# Cross-builds the host for the DE1-SoC's Cortex-A9 (armhf), runs the
# reference backend under qemu-user on a simulated sequence, and checks that
# its maps (planar and 6-DoF) equal the x86 maps bit for bit. Installs what
# the native build needs, the cross compiler, qemu-user and the armhf
# libraries when missing (CI runs this first, on a bare machine).
set -euo pipefail
cd "$(dirname "$0")/../.."

as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
if ! dpkg --print-foreign-architectures | grep -qx armhf; then
  "${as_root[@]}" dpkg --add-architecture armhf
fi
scripts/install-deps.sh g++-arm-linux-gnueabihf qemu-user ocl-icd-opencl-dev:armhf libpng-dev:armhf liblzf-dev:armhf \
  libstdc++6:armhf libzstd-dev:armhf libdeflate-dev:armhf

scripts/build.sh --target esoc-lam
cmake -S . -B build-arm -DCMAKE_TOOLCHAIN_FILE=board/de1soc/arm-linux-gnueabihf.cmake \
  -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" -DESOC_BUILD_TESTS=OFF > build-arm.log 2>&1 || { cat build-arm.log; exit 1; }
cmake --build build-arm -j "$(nproc)" --target esoc-lam >> build-arm.log 2>&1 || { tail -50 build-arm.log; exit 1; }
file build-arm/host/esoc-lam | grep -q "ARM" || { echo "build-arm/host/esoc-lam is not an ARM binary"; exit 1; }

work=build-arm/check
rm -rf "$work" && mkdir -p "$work"
build/host/esoc-lam simulate --out "$work/seq" --scans 200 --seed 2 --range-noise 0.01 --tilt 3 > /dev/null
status=0
for transform in planar 6dof; do
  build/host/esoc-lam map --backend reference --map-transform "$transform" --input "$work/seq" --out "$work/x86-$transform.pcd" > /dev/null
  qemu-arm build-arm/host/esoc-lam map --backend reference --map-transform "$transform" --input "$work/seq" \
    --out "$work/arm-$transform.pcd" > "$work/arm-$transform.txt"
  if cmp -s "$work/x86-$transform.pcd" "$work/arm-$transform.pcd"; then
    echo "armhf host under qemu: $transform map equals the x86 map bit for bit ($(grep '^map:' "$work/arm-$transform.txt"))"
  else
    echo "armhf host under qemu: $transform map DIFFERS from the x86 map"
    status=1
  fi
done
exit $status
