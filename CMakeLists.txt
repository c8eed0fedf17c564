cmake_minimum_required(VERSION 3.22...3.25)  # 3.22: Ubuntu 22.04; the presets need 3.25
project(whitted VERSION 0.1.0 DESCRIPTION "Header-only Whitted-style ray tracing of analytic scenes" LANGUAGES CXX)

set(WHITTED_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
option(WHITTED_BUILD_TESTS "Build the Catch2 tests" ${WHITTED_TOP_LEVEL})
option(WHITTED_BUILD_EXAMPLES "Build the programs: whitted-render, whitted-viewer, the gallery and the README example" ${WHITTED_TOP_LEVEL})
option(WHITTED_BUILD_BENCHMARKS "Build the Google Benchmark suites" ${WHITTED_TOP_LEVEL})
option(WHITTED_NATIVE "Compile the project's own programs for this CPU (-march=native)" OFF)
option(WHITTED_INSTALL "Install whitted's headers, package files, docs and the programs built (off under add_subdirectory)"
    ${WHITTED_TOP_LEVEL})

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# --- whitted::whitted: the core headers, no third-party dependency -------------------------
find_package(Threads REQUIRED)
add_library(whitted INTERFACE)
add_library(whitted::whitted ALIAS whitted)
# whitted/version.hpp is generated from project(VERSION) into the build tree.
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/whitted/version.hpp @ONLY)
target_include_directories(whitted INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(whitted INTERFACE cxx_std_20)
target_link_libraries(whitted INTERFACE Threads::Threads)
# Exact answers need the same rounding wherever a shape's code is inlined: GCC and Clang fuse
# a·b + c into one FMA where they see fit (GCC by default in C++), so the same ray test inlined
# into Scene::intersect, Scene::occluded and an Embree callback could differ by an ulp, and
# occluded(ray, t) could miss the very t intersect found. Fusing stays explicit (std::fma).
target_compile_options(whitted INTERFACE $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang>:-ffp-contract=off>)
# GCC's SLP vectorizer fuses anyway: packing scalar Vec3 arithmetic into vectors it emits FMAs
# despite -ffp-contract=off (seen with GCC 12 on an AVX2 target: a sphere's refined hit point
# one ulp off the packet code's, tests/test_packet.cpp; -mno-fma or no SLP and they agree). The
# packet code is explicit SIMD and loses nothing.
target_compile_options(whitted INTERFACE $<$<COMPILE_LANG_AND_ID:CXX,GNU>:-fno-tree-slp-vectorize>)

# --- whitted::native: opt-in code generation for the building machine's CPU -----------------
# The packet width follows the compiler's target: default flags give SSE (4 floats), this CPU's
# flags AVX2 (8) or AVX-512 (16), 2-2.5x faster frames. The core never forces it, since a binary
# built so runs only on CPUs like the builder's.
add_library(whitted_native INTERFACE)
add_library(whitted::native ALIAS whitted_native)
set_target_properties(whitted_native PROPERTIES EXPORT_NAME native)
target_link_libraries(whitted_native INTERFACE whitted)
target_compile_options(whitted_native INTERFACE $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang>:-march=native>)

set(whitted_components "")  # the optional components this build has, each exported on its own

# --- whitted::image_files: EXR through OpenEXR, PNG through libpng ----------------------------
# Without OpenImageIO, whose dependencies cost a program 0.2-0.6 s and 130 MB to start.
include(WhittedImageFiles)
if(TARGET OpenEXR::OpenEXR AND TARGET PNG::PNG)
    add_library(whitted_image_files INTERFACE)
    add_library(whitted::image_files ALIAS whitted_image_files)
    set_target_properties(whitted_image_files PROPERTIES EXPORT_NAME image_files)
    target_link_libraries(whitted_image_files INTERFACE whitted OpenEXR::OpenEXR PNG::PNG)
    list(APPEND whitted_components image_files)
else()
    message(STATUS "whitted: OpenEXR or libpng not found; whitted::image_files, whitted::image_io and the programs are not "
                   "built (install libopenexr-dev and libpng-dev, or run scripts/setup.sh)")
endif()

# --- whitted::image_io: every format through OpenImageIO -------------------------------------
include(WhittedOpenImageIO)
if(TARGET OpenImageIO::OpenImageIO AND TARGET whitted::image_files)
    add_library(whitted_image_io INTERFACE)
    add_library(whitted::image_io ALIAS whitted_image_io)
    set_target_properties(whitted_image_io PROPERTIES EXPORT_NAME image_io)
    target_link_libraries(whitted_image_io INTERFACE whitted_image_files OpenImageIO::OpenImageIO)
    list(APPEND whitted_components image_io)
    set(WHITTED_HAVE_IMAGE_IO TRUE)
else()
    set(WHITTED_HAVE_IMAGE_IO FALSE)
    message(STATUS "whitted: OpenImageIO not found; whitted::image_io and whitted-render are not built "
                   "(install libopenimageio-dev, or run scripts/setup.sh)")
endif()

# --- whitted::embree: scenes traversed by Embree 3 ----------------------------------------------
find_package(embree 3 QUIET)
if(TARGET embree)
    add_library(whitted_embree INTERFACE)
    add_library(whitted::embree ALIAS whitted_embree)
    set_target_properties(whitted_embree PROPERTIES EXPORT_NAME embree)
    target_link_libraries(whitted_embree INTERFACE whitted embree)
    list(APPEND whitted_components embree)
    set(WHITTED_HAVE_EMBREE TRUE)
    message(STATUS "whitted: Embree ${embree_VERSION} found; building whitted::embree")
else()
    set(WHITTED_HAVE_EMBREE FALSE)
    message(STATUS "whitted: Embree 3 not found; whitted::embree and the Embree scenes are not built "
                   "(install libembree-dev, or run scripts/setup.sh)")
endif()

# --- whitted::scene_file: scenes described in YAML (libyaml) ------------------------------------
# libyaml (Debian's libyaml-dev) has no CMake package; pkg-config finds it (yaml-0.1).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
    pkg_check_modules(whitted_libyaml QUIET IMPORTED_TARGET GLOBAL yaml-0.1)
endif()
if(TARGET PkgConfig::whitted_libyaml)
    add_library(whitted_scene_file INTERFACE)
    add_library(whitted::scene_file ALIAS whitted_scene_file)
    set_target_properties(whitted_scene_file PROPERTIES EXPORT_NAME scene_file)
    target_link_libraries(whitted_scene_file INTERFACE whitted PkgConfig::whitted_libyaml)
    list(APPEND whitted_components scene_file)
else()
    message(STATUS "whitted: libyaml not found; whitted::scene_file and --scene FILE.yaml are not built "
                   "(install libyaml-dev and pkg-config, or run scripts/setup.sh)")
endif()

# --- Warnings as errors on the project's own targets ---------------------------------------
add_library(whitted_warnings INTERFACE)
target_compile_options(whitted_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Wunused
    -Wdouble-promotion -Wimplicit-fallthrough -Werror)
# The project's targets: warnings, and this CPU's code when WHITTED_NATIVE is on.
add_library(whitted_project_options INTERFACE)
target_link_libraries(whitted_project_options INTERFACE whitted_warnings)
if(WHITTED_NATIVE)
    target_link_libraries(whitted_project_options INTERFACE whitted_native)
endif()

# --- Programs built for several x86-64 levels, chosen at start-up ---------------------------
# A package build (no WHITTED_NATIVE) of whitted-render and whitted-viewer for x86-64 carries a
# build for each lane width and runs the widest this CPU has (cmake/WhittedPrograms.cmake).
set(whitted_can_dispatch OFF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    set(whitted_can_dispatch ON)
endif()
if(whitted_can_dispatch AND NOT WHITTED_NATIVE)
    set(whitted_dispatch_default ON)
else()
    set(whitted_dispatch_default OFF)
endif()
option(WHITTED_LANE_DISPATCH "Build the programs for x86-64, x86-64-v3 and x86-64-v4 and run the widest this CPU has"
    ${whitted_dispatch_default})
if(WHITTED_LANE_DISPATCH AND NOT whitted_can_dispatch)
    message(FATAL_ERROR "WHITTED_LANE_DISPATCH needs GCC or Clang targeting x86-64")
endif()
include(WhittedPrograms)

# --- Install and export ---------------------------------------------------------------------
# The core (whitted::whitted, whitted::native) and each optional component (image_io, embree) are
# export sets of their own: whittedConfig.cmake loads a component's targets, and finds its
# dependency, only when a consumer asks for it or the dependency is there (see the config file).
if(WHITTED_INSTALL)
    install(DIRECTORY include/whitted DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/whitted/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/whitted)
    set(whitted_cmake_dir ${CMAKE_INSTALL_DATADIR}/cmake/whitted)
    install(TARGETS whitted whitted_native EXPORT whittedTargets)
    install(EXPORT whittedTargets NAMESPACE whitted:: DESTINATION ${whitted_cmake_dir})
    foreach(component IN LISTS whitted_components)
        install(TARGETS whitted_${component} EXPORT whitted_${component}_targets)
        install(EXPORT whitted_${component}_targets NAMESPACE whitted:: DESTINATION ${whitted_cmake_dir}
            FILE whitted_${component}Targets.cmake)
    endforeach()
    configure_package_config_file(cmake/whittedConfig.cmake.in
        ${CMAKE_CURRENT_BINARY_DIR}/whittedConfig.cmake INSTALL_DESTINATION ${whitted_cmake_dir})
    write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/whittedConfigVersion.cmake
        COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
    install(FILES
        ${CMAKE_CURRENT_BINARY_DIR}/whittedConfig.cmake
        ${CMAKE_CURRENT_BINARY_DIR}/whittedConfigVersion.cmake
        cmake/WhittedOpenImageIO.cmake cmake/WhittedImageFiles.cmake cmake/WhittedImath.cmake
        DESTINATION ${whitted_cmake_dir})
    # pkg-config, for Meson and Make users of the header-only core; arch-independent like the headers.
    configure_file(cmake/whitted.pc.in ${CMAKE_CURRENT_BINARY_DIR}/whitted.pc @ONLY)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/whitted.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)
    install(FILES LICENSE README.md CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
    install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
endif()

# --- Project programs -------------------------------------------------------------------------
if(WHITTED_BUILD_EXAMPLES OR WHITTED_BUILD_TESTS OR WHITTED_BUILD_BENCHMARKS)
    add_subdirectory(examples/scenes)
    add_subdirectory(examples/allocation_counter)
endif()
if(WHITTED_BUILD_EXAMPLES)
    add_subdirectory(examples)
endif()
if(WHITTED_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(WHITTED_BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()
