# The programs built for every x86-64 level on a CPU without AVX, emulated by qemu-user
# (`-cpu Nehalem`: SSE4.2, no AVX): the launcher reads that CPU's CPUID and runs the baseline
# build; the baseline build runs there and draws the pictures the host's widest build draws; and
# the x86-64-v3 build does not run there (else the emulated CPU would prove nothing).
# Arguments: LAUNCHER, QEMU_X86_64, WORK_DIR.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/host ${WORK_DIR}/launched ${WORK_DIR}/baseline ${WORK_DIR}/v3)
set(no_avx ${QEMU_X86_64} -cpu Nehalem)

function(run dir expect_rc output_var)
    execute_process(COMMAND ${ARGN} render ${dir} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(expect_rc STREQUAL "fails")
        if(rc EQUAL 0)
            message(FATAL_ERROR "'${ARGN}' ran on a CPU without AVX: ${out}")
        endif()
    elseif(NOT rc EQUAL expect_rc)
        message(FATAL_ERROR "'${ARGN}': exit ${rc}, expected ${expect_rc}: ${out}${err}")
    endif()
    set(${output_var} "${out}${err}" PARENT_SCOPE)
endfunction()

run(${WORK_DIR}/host 0 host_out ${LAUNCHER})
run(${WORK_DIR}/launched 0 out ${no_avx} ${LAUNCHER})
# The launcher replaces itself with the build it chose (which qemu-user does not follow: that
# build runs on the host), and the build names its level.
if(NOT out MATCHES "^lanes: x86-64 \\(")
    message(FATAL_ERROR "on a CPU without AVX the launcher ran '${out}', expected the x86-64 build")
endif()
run(${WORK_DIR}/baseline 0 baseline_out ${no_avx} ${LAUNCHER}-x86-64)
execute_process(COMMAND ${LAUNCHER} compare ${WORK_DIR}/host ${WORK_DIR}/baseline
    RESULT_VARIABLE rc OUTPUT_VARIABLE differences)
message(STATUS "host: ${host_out}without AVX: ${baseline_out}${differences}")
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the baseline build's pictures on a CPU without AVX differ from the host's by more than 2/255")
endif()
run(${WORK_DIR}/v3 fails out ${no_avx} ${LAUNCHER}-x86-64-v3)
