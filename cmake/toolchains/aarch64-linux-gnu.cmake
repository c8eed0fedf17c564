# Cross-compiling for 64-bit Arm Linux with Debian's GCC cross compiler
# (apt-get install g++-aarch64-linux-gnu qemu-user); tests run under qemu-user.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
# The C library is the cross compiler's (in its sysroot): the guest's loader would otherwise take
# Debian's multiarch libc6:arm64 from /lib/aarch64-linux-gnu first (libyaml-dev:arm64 brings it),
# a different build than the loader's, and programs hang. LD_LIBRARY_PATH=/lib, which qemu
# prefixes with the sysroot, puts the sysroot's libraries first.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /usr/aarch64-linux-gnu -E LD_LIBRARY_PATH=/lib)
# Libraries and headers of the target come from its sysroot, or from Debian's multiarch arm64
# packages (libyaml-dev:arm64, which pkg-config finds through its arm64 directory); CMake
# packages (Catch2's, which is header-only for this use) may come from the host.
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu /)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
