# Cross-building for aarch64 (Raspberry Pi 4/5 on Debian 12 / Raspberry Pi OS arm64) with
# Debian's multiarch toolchain: crossbuild-essential-arm64 and the `:arm64` -dev packages,
# which install into /usr/lib/aarch64-linux-gnu beside the host's libraries (no sysroot).
# Used by the `aarch64` preset; deploy/cross-test-aarch64.sh installs what it needs.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)

# Libraries and CMake package files only from the target's multiarch directories and the
# architecture-independent /usr/share; programs (pkg-config, glslang, …) from the host.
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu /usr)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

# pkg-config answers for the target, never for the host.
set(ENV{PKG_CONFIG_LIBDIR} "/usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_PATH} "")

# Test executables (and gtest discovery at build time) run under qemu-user. The :arm64
# packages bring their own loader (/lib/ld-linux-aarch64.so.1) and libc into the multiarch
# directories, so no -L prefix is needed; `-L /usr/aarch64-linux-gnu` (the cross toolchain's
# libc) made qemu 7.2 spin forever in the first pthread_create.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64-static)

# `cpack -G DEB` in build-aarch64 makes _arm64.deb packages (not the build machine's arch);
# dpkg-shlibdeps resolves their library dependencies against the :arm64 packages.
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE arm64)
