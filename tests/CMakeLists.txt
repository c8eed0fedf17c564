find_package(Catch2 2 REQUIRED)
include(Catch)

# Debian's Catch2WithMain is a library built for the host's libstdc++; builds with another
# standard library or for another architecture compile Catch2's main themselves.
option(WHITTED_CATCH_MAIN_FROM_SOURCE "Compile Catch2's main with this build's toolchain" OFF)
if(WHITTED_CATCH_MAIN_FROM_SOURCE)
    add_library(whitted_catch_main STATIC catch_main.cpp)
    target_link_libraries(whitted_catch_main PUBLIC Catch2::Catch2)
    target_compile_features(whitted_catch_main PUBLIC cxx_std_20)  # as the tests: Catch2 sees string_view
    set(whitted_catch_main whitted_catch_main)
else()
    set(whitted_catch_main Catch2::Catch2WithMain)
endif()

# Core tests: no dependency beyond the core headers and the lab scenes, which are scene files
# (libyaml reads them).
if(NOT TARGET whitted_scenes)
    message(WARNING "whitted: libyaml not found; the tests are not built (install libyaml-dev, or run scripts/setup.sh)")
    return()
endif()
add_executable(whitted-tests
    test_main_helpers.hpp
    test_vec_transform.cpp
    test_quadratic.cpp
    test_sphere.cpp
    test_plane.cpp
    test_camera.cpp
    test_scene.cpp
    test_integrator.cpp
    test_noise.cpp
    test_materials.cpp
    test_cone.cpp
    test_csg.cpp
    test_refraction.cpp
    test_accuracy.cpp
    test_packet.cpp
    test_frame_budget.cpp
    test_frames_and_regions.cpp
    test_ray_cone.cpp
    test_csg_tree.cpp
    test_scene_file.cpp
    test_ply.cpp
    test_yaml_subset.cpp
    test_settings.cpp
    test_extend.cpp
    test_triangle_mesh.cpp
    test_mesh_file.cpp
    test_texture_coordinates.cpp)
target_link_libraries(whitted-tests PRIVATE whitted::whitted whitted_scenes ${whitted_catch_main} whitted_project_options)
# GCC's AddressSanitizer marks the scope of every temporary; in test_packet.cpp (each lab scene
# rendered in packets, much of it inlined into a few test functions) that made the one file
# compile for more than 28 minutes of CPU, against about 4 without it (2-core AMD EPYC, Zen 5).
# Use-after-scope stays checked in every other file.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
    set_source_files_properties(test_packet.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize-address-use-after-scope")
endif()
# The scene-file tests read the example scenes from disk, and replay what the fuzzer found
# (tests/fuzz/run.sh fuzzes) through the loader, builder and tracer, in every build (the
# sanitizer build's run is the one that matters).
target_compile_definitions(whitted-tests PRIVATE WHITTED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WHITTED_EXAMPLE_SCENES="${PROJECT_SOURCE_DIR}/examples/scenes"
    WHITTED_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus"
    WHITTED_EXTEND_DIR="${PROJECT_SOURCE_DIR}/examples/extend")
# The shape and material a user would write (examples/extend), tested through every path.
target_include_directories(whitted-tests PRIVATE ${PROJECT_SOURCE_DIR}/examples/extend)
catch_discover_tests(whitted-tests TEST_PREFIX "core: ")

# Builds for another standard library or architecture draw the lab's pictures and compare them
# with the same program built by the host's compiler for x86-64 (tests/portable).
option(WHITTED_PICTURES_AGAINST_HOST "Test that this build's pictures agree with the host's x86-64 build" OFF)
if(WHITTED_PICTURES_AGAINST_HOST)
    whitted_add_program(whitted-lab-pictures NO_INSTALL SOURCES portable/lab_pictures.cpp
        LIBRARIES whitted::whitted whitted_scenes)
    set(WHITTED_HOST_CXX g++ CACHE STRING "The host's C++ compiler, for the reference pictures")
    set(WHITTED_HOST_PICTURES_DIR ${CMAKE_CURRENT_BINARY_DIR}/host-pictures CACHE PATH
        "Where the host's reference pictures are kept (builds may share it)")
    string(REPLACE ";" "," emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
    add_test(NAME "core: the lab's pictures agree with the host's x86-64 build within 2/255"
        COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:whitted-lab-pictures> "-DEMULATOR=${emulator}"
            -DHOST_CXX=${WHITTED_HOST_CXX} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DGENERATED_DIR=${WHITTED_SCENES_GENERATED_DIR}
            -DVERSION_INCLUDE_DIR=${PROJECT_BINARY_DIR}/include
            -DREFERENCE_DIR=${WHITTED_HOST_PICTURES_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/portable-pictures -P ${CMAKE_CURRENT_SOURCE_DIR}/portable/check_pictures.cmake)
endif()

# A program built for each x86-64 level behind its launcher, as a package builds whitted-render
# and whitted-viewer: the lab pictures' program, which is small (tests/portable).
option(WHITTED_TEST_LANE_DISPATCH "Test the programs' launcher with a small program built for each x86-64 level" OFF)
if(WHITTED_TEST_LANE_DISPATCH AND whitted_can_dispatch)
    whitted_add_program(whitted-lab-pictures-dispatch DISPATCH ON NO_INSTALL SOURCES portable/lab_pictures.cpp
        LIBRARIES whitted::whitted whitted_scenes)
    add_test(NAME "programs: the launcher runs the widest build this CPU has; every build draws the same pictures"
        COMMAND ${CMAKE_COMMAND} -DLAUNCHER=$<TARGET_FILE:whitted-lab-pictures-dispatch>
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/lane-dispatch -P ${CMAKE_CURRENT_SOURCE_DIR}/portable/check_dispatch.cmake)
    # qemu-user emulates an older CPU's instruction set (and its CPUID), so the launcher and the
    # baseline build can be run on a CPU without AVX.
    find_program(WHITTED_QEMU_X86_64 qemu-x86_64)
    if(WHITTED_QEMU_X86_64)
        add_test(NAME "programs: on a CPU without AVX (qemu's Nehalem) the launcher picks the baseline build, which runs there"
            COMMAND ${CMAKE_COMMAND} -DLAUNCHER=$<TARGET_FILE:whitted-lab-pictures-dispatch>
                -DQEMU_X86_64=${WHITTED_QEMU_X86_64} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/lane-dispatch-no-avx
                -P ${CMAKE_CURRENT_SOURCE_DIR}/portable/check_no_avx.cmake)
    endif()
endif()

# The allocation counter exists only in builds without sanitizers (release, debug).
if(TARGET whitted_allocation_counter)
    add_executable(whitted-allocation-tests test_allocations.cpp)
    target_link_libraries(whitted-allocation-tests PRIVATE whitted::whitted whitted_scenes whitted_allocation_counter
        ${whitted_catch_main} whitted_project_options)
    catch_discover_tests(whitted-allocation-tests TEST_PREFIX "allocations: ")
endif()

if(TARGET whitted::image_io)
    add_executable(whitted-io-tests test_image_io.cpp test_image_texture.cpp)
    target_link_libraries(whitted-io-tests PRIVATE whitted::image_io whitted::scene_file ${whitted_catch_main} whitted_project_options)
    catch_discover_tests(whitted-io-tests TEST_PREFIX "io: ")
endif()

if(TARGET whitted::embree)
    add_executable(whitted-embree-tests test_embree.cpp test_embree_exactness.cpp test_embree_mesh.cpp embree_sweep.hpp embree_checks.hpp)
    target_link_libraries(whitted-embree-tests PRIVATE whitted::embree whitted_scenes ${whitted_catch_main} whitted_project_options)
    target_include_directories(whitted-embree-tests PRIVATE ${PROJECT_SOURCE_DIR}/examples/extend)
    target_compile_definitions(whitted-embree-tests PRIVATE WHITTED_EXTEND_DIR="${PROJECT_SOURCE_DIR}/examples/extend")
    catch_discover_tests(whitted-embree-tests TEST_PREFIX "embree: ")
endif()

# A program's --version prints the package version, and its --help the defaults of the preset it
# starts from (samples per pixel, Fresnel model).
function(whitted_program_says_who_it_is prefix name program preset spp fresnel)
    add_test(NAME "${prefix}: --version prints the package version" COMMAND ${program} --version)
    set_tests_properties("${prefix}: --version prints the package version" PROPERTIES
        PASS_REGULAR_EXPRESSION "^${name} ${PROJECT_VERSION}\nlanes: [a-z0-9-]+ \\([^()\n]+, [0-9]+ float lanes\\)\n$")
    set(help "${prefix}: --help shows the defaults of the ${preset} preset, which the program starts from")
    add_test(NAME "${help}" COMMAND ${program} --help)
    set_tests_properties("${help}" PROPERTIES
        PASS_REGULAR_EXPRESSION "--spp INT=${spp} .*--fresnel TEXT:.none,schlick,exact.=${fresnel}\n")
endfunction()

if(TARGET whitted-render)
    add_subdirectory(cli)
    # docs/farm.md's recipes end to end: GNU parallel, and a Slurm cluster the test starts itself.
    find_program(IDIFF idiff REQUIRED)
    add_test(NAME "farm: frames and regions through GNU parallel and a local Slurm cluster equal single renders"
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/farm/farm.sh $<TARGET_FILE:whitted-render> ${IDIFF} ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/farm)
    set_tests_properties("farm: frames and regions through GNU parallel and a local Slurm cluster equal single renders"
        PROPERTIES TIMEOUT 400 RUN_SERIAL TRUE)
endif()
if(TARGET whitted-viewer AND TARGET whitted-render)
    add_subdirectory(viewer)
endif()

# Scene::add's compile-time rule, met as a user's compiler reports it: the same file fails with
# the rule's message when the object's type is not listed, and compiles when it is.
separate_arguments(whitted_cxx_flags NATIVE_COMMAND "${CMAKE_CXX_FLAGS}")
foreach(listed IN ITEMS OFF ON)
    set(definition "")
    set(name "scene: adding an object of a type the Scene does not list fails to compile, naming the rule")
    if(listed)
        set(definition -DWHITTED_LIST_THE_TYPE)
        set(name "scene: the same code with the type listed compiles")
    endif()
    add_test(NAME "${name}"
        COMMAND ${CMAKE_CXX_COMPILER} ${whitted_cxx_flags} -std=c++20 -fsyntax-only ${definition}
            -I${PROJECT_SOURCE_DIR}/include -I${PROJECT_BINARY_DIR}/include
            ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/scene_add_unlisted.cpp)
    if(NOT listed)
        set_tests_properties("${name}" PROPERTIES
            PASS_REGULAR_EXPRESSION "Scene::add: the object's type .* is not one of this Scene's object types")
    endif()
endforeach()

# The installed package, met as a consumer meets it: this build installed into a scratch prefix
# (the fixture), then separate projects configured and built against it, each in its own
# directory (they run in parallel). The package is the same whichever compiler built the tests:
# a second release build (release-gcc) leaves these to the first.
option(WHITTED_TEST_PACKAGE "Test the installed package as consumers meet it" ON)
if(WHITTED_TEST_PACKAGE)
set(whitted_install_prefix ${CMAKE_CURRENT_BINARY_DIR}/package/prefix)
set(programs "")
foreach(program IN ITEMS whitted-render whitted-viewer)
    if(TARGET ${program})
        list(APPEND programs ${program})
    endif()
endforeach()
string(JOIN "," whitted_installed_programs ${programs})  # commas: add_test splits arguments at ';'

function(whitted_package_test name mode)
    cmake_parse_arguments(ARG "" "COMPONENTS;DISABLE;EXPECT_TARGETS;EXPECT_FAILURE" "" ${ARGN})
    string(MAKE_C_IDENTIFIER "${name}" work)
    add_test(NAME "install: ${name}"
        COMMAND ${CMAKE_COMMAND}
            -DMODE=${mode}
            -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DPREFIX=${whitted_install_prefix}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package/${work}
            -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
            -DGENERATOR=${CMAKE_GENERATOR}
            "-DCOMPONENTS=${ARG_COMPONENTS}" "-DDISABLE=${ARG_DISABLE}"
            "-DEXPECT_TARGETS=${ARG_EXPECT_TARGETS}" "-DEXPECT_FAILURE=${ARG_EXPECT_FAILURE}"
            "-DPROGRAMS=${whitted_installed_programs}" "-DHELP2MAN=${WHITTED_HELP2MAN}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_install.cmake)
    if(mode STREQUAL "install")
        set_tests_properties("install: ${name}" PROPERTIES FIXTURES_SETUP whitted_package)
    elseif(NOT mode STREQUAL "subdirectory")
        set_tests_properties("install: ${name}" PROPERTIES FIXTURES_REQUIRED whitted_package)
    endif()
endfunction()

whitted_package_test("the package installs headers, version, CMake and pkg-config files, programs, docs" install)
whitted_package_test("the core header-only library is usable through pkg-config, without CMake" pkgconfig)
whitted_package_test("add_subdirectory of the source tree builds the README example" subdirectory)
set(all_components "whitted,native")
if(TARGET whitted::image_files)
    string(APPEND all_components ",image_files")
endif()
if(TARGET whitted::image_io)
    string(APPEND all_components ",image_io")
endif()
if(TARGET whitted::embree)
    string(APPEND all_components ",embree")
endif()
whitted_package_test("a consumer naming no component gets every installed one, cleanly configured" consumer
    EXPECT_TARGETS "${all_components}")
whitted_package_test("a consumer without Embree, OpenImageIO or OpenEXR configures and builds with the core" consumer
    DISABLE "embree,OpenImageIO,OpenEXR" EXPECT_TARGETS "whitted,native")
if(TARGET whitted::embree)
    whitted_package_test("a consumer asking for the embree component alone gets it without OpenImageIO" consumer
        COMPONENTS embree DISABLE OpenImageIO EXPECT_TARGETS "whitted,native,embree")
    whitted_package_test("asking for the embree component without Embree fails, naming the package" consumer
        COMPONENTS embree DISABLE embree EXPECT_FAILURE "apt-get install libembree-dev")
endif()
if(TARGET whitted::image_io)
    whitted_package_test("a consumer asking for the image_io component alone gets it without Embree" consumer
        COMPONENTS image_io DISABLE embree EXPECT_TARGETS "whitted,native,image_files,image_io")
    whitted_package_test("asking for the image_io component without OpenImageIO fails, naming the package" consumer
        COMPONENTS image_io DISABLE OpenImageIO EXPECT_FAILURE "apt-get install libopenimageio-dev")
endif()
whitted_package_test("asking for an unknown component fails, naming it" consumer
    COMPONENTS sparkles EXPECT_FAILURE "Unknown component 'sparkles'")
endif()

if(CMAKE_GENERATOR STREQUAL "Ninja" AND TARGET whitted-render)
    add_test(NAME "demo: scripts/demo.sh builds only the program it runs"
        COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DNINJA=${CMAKE_MAKE_PROGRAM} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_demo_targets.cmake)
endif()

add_test(NAME "readme: the library example is examples/hello/hello.cpp verbatim"
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_readme_example.cmake)

