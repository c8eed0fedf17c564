# Checks of the installed package, one per MODE, against a scratch install of the build at
# BUILD_DIR into PREFIX (MODE=install makes it; the others need it, as a CTest fixture):
#   install       the install tree holds the headers, version.hpp, the CMake and pkg-config
#                 files, the programs built (which print the version), LICENSE, README,
#                 CHANGELOG and the docs
#   consumer      tests/consumer configured with COMPONENTS and the packages in DISABLE hidden
#                 (CMAKE_DISABLE_FIND_PACKAGE_<name>): the configure output is clean, the targets
#                 it gets are EXPECT_TARGETS, and every program it builds runs; or, with
#                 EXPECT_FAILURE, the configure fails and says EXPECT_FAILURE
#   pkgconfig     the core compiled with `pkg-config --cflags --libs whitted` and no CMake
#   subdirectory  a project that add_subdirectory()s the source tree builds the README example
function(run)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
        WORKING_DIRECTORY ${WORK_DIR})
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "step failed (${rc}): ${ARGN}\n${out}\n${err}")
    endif()
    set(output "${out}${err}" PARENT_SCOPE)
endfunction()

# A newcomer reads any warning, or Imath's missing-file notice, as an error.
function(require_clean_configure output)
    foreach(noise IN ITEMS "CMake Warning" "does not exist" "CMake Deprecation Warning")
        string(FIND "${output}" "${noise}" at)
        if(NOT at EQUAL -1)
            message(FATAL_ERROR "configure output is not clean (\"${noise}\"):\n${output}")
        endif()
    endforeach()
endfunction()

function(run_programs build_dir)
    file(GLOB programs LIST_DIRECTORIES false ${build_dir}/consumer* ${build_dir}/hello)
    foreach(program IN LISTS programs)
        if(program MATCHES "consumer_io$")
            run(${program} ${build_dir}/out.png)
        else()
            run(${program})
        endif()
        message(STATUS "${program}: ${output}")
    endforeach()
endfunction()

function(lanes_of program)
    run(${program})
    string(REGEX MATCH "lanes: ([0-9]+)" _ "${output}")
    set(lanes ${CMAKE_MATCH_1} PARENT_SCOPE)
endfunction()

file(MAKE_DIRECTORY ${WORK_DIR})
set(common_args --no-warn-unused-cli -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release)

if(MODE STREQUAL "install")
    file(REMOVE_RECURSE ${PREFIX})
    run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})
    foreach(file IN ITEMS include/whitted/whitted.hpp include/whitted/version.hpp
            share/cmake/whitted/whittedConfig.cmake share/cmake/whitted/whittedTargets.cmake
            share/pkgconfig/whitted.pc
            share/doc/whitted/LICENSE share/doc/whitted/README.md share/doc/whitted/CHANGELOG.md)
        if(NOT EXISTS ${PREFIX}/${file})
            message(FATAL_ERROR "the install tree lacks ${file}")
        endif()
    endforeach()
    # The CHANGELOG is kept: it has an entry for the version being installed.
    file(READ ${PREFIX}/include/whitted/version.hpp version_header)
    string(REGEX MATCH "WHITTED_VERSION_STRING \"([^\"]+)\"" _ "${version_header}")
    file(READ ${PREFIX}/share/doc/whitted/CHANGELOG.md changelog)
    string(FIND "${changelog}" "## [${CMAKE_MATCH_1}]" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "CHANGELOG.md has no '## [${CMAKE_MATCH_1}]' entry for the installed version")
    endif()
    set(version ${CMAKE_MATCH_1})
    # The programs this build has (PROGRAMS) are installed and say the package's version.
    string(REPLACE "," ";" programs "${PROGRAMS}")
    foreach(name IN LISTS programs)
        if(NOT EXISTS ${PREFIX}/bin/${name})
            message(FATAL_ERROR "${name} was built but not installed in bin/")
        endif()
        run(${PREFIX}/bin/${name} --version)
        # The version, then the lanes the build renders with.
        if(NOT output MATCHES "^${name} ${version}\nlanes: [a-z0-9-]+ \\([^()\n]+, [0-9]+ float lanes\\)\n$")
            message(FATAL_ERROR "${name} --version printed '${output}', expected '${name} ${version}' and a lanes line")
        endif()
    endforeach()
    if(NOT EXISTS ${PREFIX}/share/doc/whitted/design.md)
        message(FATAL_ERROR "the docs are not installed in share/doc/whitted")
    endif()
    message(STATUS "install tree complete, version ${version}")

elseif(MODE STREQUAL "consumer")
    set(build ${WORK_DIR}/build)
    file(REMOVE_RECURSE ${build})
    set(args ${common_args} -DCMAKE_PREFIX_PATH=${PREFIX} -DHELLO_SOURCE=${SOURCE_DIR}/examples/hello/hello.cpp)
    if(COMPONENTS)
        string(REPLACE "," ";" components "${COMPONENTS}")
        list(APPEND args "-DWHITTED_COMPONENTS=${components}")
    endif()
    string(REPLACE "," ";" disabled "${DISABLE}")
    foreach(package IN LISTS disabled)
        list(APPEND args -DCMAKE_DISABLE_FIND_PACKAGE_${package}=ON)
    endforeach()
    execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${build} ${args}
        RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(EXPECT_FAILURE)
        string(FIND "${out}${err}" "${EXPECT_FAILURE}" at)
        if(rc EQUAL 0 OR at EQUAL -1)
            message(FATAL_ERROR "configure should fail saying \"${EXPECT_FAILURE}\" (exit ${rc}):\n${out}${err}")
        endif()
        message(STATUS "configure failed as it should:\n${err}")
        return()
    endif()
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "configure failed (${rc}):\n${out}\n${err}")
    endif()
    require_clean_configure("${out}${err}")
    file(READ ${build}/targets.txt targets)
    string(REPLACE ";" "," targets "${targets}")
    if(NOT targets STREQUAL EXPECT_TARGETS)
        message(FATAL_ERROR "the package gave targets '${targets}', expected '${EXPECT_TARGETS}'")
    endif()
    run(${CMAKE_COMMAND} --build ${build})
    run_programs(${build})
    if(EXISTS ${build}/hello AND NOT EXISTS ${WORK_DIR}/hello.png)
        message(FATAL_ERROR "the README example wrote no hello.png")
    endif()
    # whitted::native widens the packets where the CPU can (default x86-64 flags give SSE2's 4).
    lanes_of(${build}/consumer)
    set(default_lanes ${lanes})
    lanes_of(${build}/consumer_native)
    file(READ /proc/cpuinfo cpuinfo)
    if(lanes LESS default_lanes OR (cpuinfo MATCHES " avx2 " AND NOT lanes GREATER default_lanes))
        message(FATAL_ERROR "whitted::native gives ${lanes} float lanes, default flags ${default_lanes}")
    endif()
    message(STATUS "targets ${targets}; float lanes ${default_lanes} by default, ${lanes} with whitted::native")

elseif(MODE STREQUAL "pkgconfig")
    find_program(PKG_CONFIG pkg-config REQUIRED)
    set(ENV{PKG_CONFIG_PATH} ${PREFIX}/share/pkgconfig)
    run(${PKG_CONFIG} --cflags --libs whitted)
    string(STRIP "${output}" flags)
    separate_arguments(flags UNIX_COMMAND "${flags}")
    run(${PKG_CONFIG} --modversion whitted)
    string(STRIP "${output}" version)
    run(${CXX_COMPILER} -std=c++20 -O1 "-DPACKAGE_VERSION=\"${version}\"" ${flags}
        ${SOURCE_DIR}/tests/consumer/main.cpp -o ${WORK_DIR}/consumer_pc ${flags})
    run(${WORK_DIR}/consumer_pc)
    message(STATUS "pkg-config flags: ${flags}; ${output}")

elseif(MODE STREQUAL "subdirectory")
    set(build ${WORK_DIR}/build)
    file(REMOVE_RECURSE ${build})
    run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer/subdirectory -B ${build} ${common_args}
        -DWHITTED_SOURCE=${SOURCE_DIR})
    require_clean_configure("${output}")
    run(${CMAKE_COMMAND} --build ${build})
    run(${build}/hello)
    if(NOT EXISTS ${WORK_DIR}/hello.png)
        message(FATAL_ERROR "the README example wrote no hello.png")
    endif()
    message(STATUS "add_subdirectory consumer built and ran the README example")

else()
    message(FATAL_ERROR "unknown MODE '${MODE}'")
endif()
