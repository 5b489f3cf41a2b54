# Cross-building the host for the DE1-SoC's dual Cortex-A9 (ARMv7-A, hard
# float) with Debian's cross compiler and armhf multiarch libraries:
#   cmake -S . -B build-arm -DCMAKE_TOOLCHAIN_FILE=board/de1soc/arm-linux-gnueabihf.cmake
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR armv7l)
set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabihf-g++)
# The Cortex-A9 of the Cyclone V SoC: VFPv3 and NEON, no VFPv4 fused multiply-add.
set(CMAKE_C_FLAGS_INIT "-mcpu=cortex-a9 -mfpu=neon -mfloat-abi=hard")
set(CMAKE_CXX_FLAGS_INIT "-mcpu=cortex-a9 -mfpu=neon -mfloat-abi=hard")
# Libraries and headers from the armhf multiarch tree; headers-only packages
# (Eigen, nanoflann, OpenCL headers) are shared with the build machine.
set(CMAKE_LIBRARY_ARCHITECTURE arm-linux-gnueabihf)
set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-linux-gnueabihf /usr/arm-linux-gnueabihf)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
# pkg-config's packages (the MCAP writer's zstd and libdeflate) from the
# armhf tree too, not the build machine's.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/arm-linux-gnueabihf/pkgconfig:/usr/share/pkgconfig)
# Run cross-built programs (tests, checks) under qemu-user.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-arm)
