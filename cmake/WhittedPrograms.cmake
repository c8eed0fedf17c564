# whitted_add_program(NAME SOURCES src... LIBRARIES lib... [DEFINITIONS def...] [DISPATCH ON|OFF]
#                     [NO_INSTALL])
#
# One of the project's programs. Without dispatch it is one executable, built for this CPU when
# WHITTED_NATIVE is on. With dispatch (x86-64 only) it is built three times, for the x86-64
# baseline (SSE2: 4 float lanes), x86-64-v3 (AVX2 and FMA: 8) and x86-64-v4 (AVX-512: 16), as
# NAME-<level>, and NAME is a small launcher that runs the build for the widest lanes this CPU
# has (examples/common/lane_launcher.cpp). The builds for each level go to the launcher's
# directory in the build tree and to libexec/whitted when installed.
set(WHITTED_LANE_LEVELS x86-64 x86-64-v3 x86-64-v4)

function(whitted_add_program name)
    cmake_parse_arguments(ARG "NO_INSTALL" "DISPATCH" "SOURCES;LIBRARIES;DEFINITIONS" ${ARGN})
    if(NOT ARG_DISPATCH)
        add_executable(${name} ${ARG_SOURCES})
        target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} whitted_project_options)
        target_compile_definitions(${name} PRIVATE ${ARG_DEFINITIONS})
        if(WHITTED_NATIVE)
            target_compile_definitions(${name} PRIVATE WHITTED_PROGRAM_LANES="native")
        endif()
        if(NOT ARG_NO_INSTALL)
            install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
        endif()
        return()
    endif()
    set(levels "")
    foreach(level IN LISTS WHITTED_LANE_LEVELS)
        add_executable(${name}-${level} ${ARG_SOURCES})
        target_link_libraries(${name}-${level} PRIVATE ${ARG_LIBRARIES} whitted_warnings)
        target_compile_options(${name}-${level} PRIVATE -march=${level})
        target_compile_definitions(${name}-${level} PRIVATE ${ARG_DEFINITIONS} WHITTED_PROGRAM_LANES="${level}")
        if(NOT ARG_NO_INSTALL)
            install(TARGETS ${name}-${level} RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/whitted)
        endif()
        list(APPEND levels ${name}-${level})
    endforeach()
    add_executable(${name} ${PROJECT_SOURCE_DIR}/examples/common/lane_launcher.cpp)
    file(RELATIVE_PATH libexec_from_bin ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
        ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBEXECDIR}/whitted)
    target_compile_definitions(${name} PRIVATE WHITTED_PROGRAM_NAME="${name}"
        WHITTED_LIBEXEC_FROM_BIN="${libexec_from_bin}")
    target_link_libraries(${name} PRIVATE whitted_warnings)
    target_compile_features(${name} PRIVATE cxx_std_20)
    add_dependencies(${name} ${levels})  # building the program builds what it runs
    if(NOT ARG_NO_INSTALL)
        install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    endif()
endfunction()
