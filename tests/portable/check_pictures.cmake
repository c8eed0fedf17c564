# The lab's pictures drawn by this build (another standard library, or another architecture run
# under its emulator) against the same program built by the host's GCC for x86-64, as a consumer
# of the core would build it. Arguments: PROGRAM, EMULATOR (comma-separated, may be empty),
# HOST_CXX, SOURCE_DIR, GENERATED_DIR (the built-in scene files), WORK_DIR.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/host ${WORK_DIR}/this)
string(REPLACE "," ";" emulator "${EMULATOR}")

execute_process(
    COMMAND ${HOST_CXX} -std=c++20 -O2 -ffp-contract=off -fno-tree-slp-vectorize -pthread
        -I${SOURCE_DIR}/include -I${SOURCE_DIR}/examples -I${GENERATED_DIR}
        ${SOURCE_DIR}/tests/portable/lab_pictures.cpp -o ${WORK_DIR}/host-pictures -lyaml
    RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "building the host's reference with ${HOST_CXX} failed")
endif()
execute_process(COMMAND ${WORK_DIR}/host-pictures render ${WORK_DIR}/host RESULT_VARIABLE rc OUTPUT_VARIABLE host_lanes)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the host's reference failed to render")
endif()
execute_process(COMMAND ${emulator} ${PROGRAM} render ${WORK_DIR}/this RESULT_VARIABLE rc OUTPUT_VARIABLE this_lanes)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${PROGRAM} failed to render")
endif()
message(STATUS "host (x86-64, ${HOST_CXX}) ${host_lanes}this build ${this_lanes}")
# More than one lane: a toolchain that silently fell back to scalars would pass the comparison.
if(NOT this_lanes MATCHES ", ([0-9]+) float lanes" OR CMAKE_MATCH_1 LESS 4)
    message(FATAL_ERROR "this build renders with fewer than 4 float lanes: ${this_lanes}")
endif()
execute_process(COMMAND ${WORK_DIR}/host-pictures compare ${WORK_DIR}/host ${WORK_DIR}/this
    RESULT_VARIABLE rc OUTPUT_VARIABLE differences)
message(STATUS "${differences}")
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pictures differ by more than 2/255 from the host's")
endif()
