# armhf.cmake: cross build for the Zynq-7000's Cortex-A9 (Debian armhf) with
# Debian's cross toolchain and multiarch libraries (docs/fpga.md):
#   sudo apt-get install crossbuild-essential-armhf
#   sudo dpkg --add-architecture armhf && sudo apt-get update
#   sudo apt-get install libopencv-dev:armhf libeigen3-dev libceres-dev:armhf \
#     libgtest-dev:armhf libgmock-dev:armhf libbenchmark-dev:armhf
#   cmake -S . -B build-armhf -DCMAKE_TOOLCHAIN_FILE=cmake/armhf.cmake
#   cmake --build build-armhf --target eslam
# Libraries and CMake packages are found under the multiarch directory
# /usr/lib/arm-linux-gnueabihf; programs (verilator) are the host's.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_LIBRARY_ARCHITECTURE arm-linux-gnueabihf)

set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabihf-g++)

# Cortex-A9 with NEON and hard float, as Debian armhf (ARMv7-A, VFPv3-D16)
# plus the NEON the Zynq-7000 has.
set(CMAKE_C_FLAGS_INIT "-mcpu=cortex-a9 -mfpu=neon -mfloat-abi=hard")
set(CMAKE_CXX_FLAGS_INIT "-mcpu=cortex-a9 -mfpu=neon -mfloat-abi=hard")

# Tests cannot run on the build machine without qemu-user (qemu-arm -L
# /usr/arm-linux-gnueabihf); point CMake's emulator at it when installed.
find_program(ESLAM_QEMU_ARM qemu-arm)
if(ESLAM_QEMU_ARM)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${ESLAM_QEMU_ARM} -L /usr/arm-linux-gnueabihf)
endif()

# Programs from the host, everything else for the target.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/arm-linux-gnueabihf/pkgconfig:/usr/share/pkgconfig)
