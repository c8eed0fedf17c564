# The frame budget refines a still view into the image whitted-render writes with 64 samples
# per pixel: the viewer renders one sample of the same (0, 2)-sequence per frame and averages
# them. Float sums in another order: agreement to 1e-4 (linear), not to the bit.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(args --scene ${SCENE} --preset realtime --width 160 --height 120 --time 0.3 --yaw -0.9 --pitch 0.25)
execute_process(COMMAND ${CMAKE_COMMAND} -E env SDL_VIDEODRIVER=dummy ${VIEWER} ${args} --paused --budget 5 --frames 1000
        --screenshot ${WORK}/viewer.exr
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "viewer failed (${rc}): ${out}${err}")
endif()
# It stopped on its own once the pattern was complete, long before 1000 frames.
if(NOT out MATCHES "([0-9]+) frames of ${SCENE}")
    message(FATAL_ERROR "no frame statistics: ${out}")
endif()
if(NOT CMAKE_MATCH_1 LESS 1000 OR CMAKE_MATCH_1 LESS 64)
    message(FATAL_ERROR "expected the budget frames of the first 250 ms, then 64 refinement frames and a stop, got ${CMAKE_MATCH_1}: ${out}")
endif()
execute_process(COMMAND ${RENDER} ${args} --spp 64 --out ${WORK}/render.exr RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "render failed: ${err}")
endif()
execute_process(COMMAND ${IDIFF} -fail 1e-4 -warn 1e-5 ${WORK}/viewer.exr ${WORK}/render.exr RESULT_VARIABLE rc OUTPUT_VARIABLE out)
# idiff exits 0 for identical, 1 for differences within the warning threshold, 2+ beyond -fail.
if(rc GREATER 1)
    message(FATAL_ERROR "the refined view differs from the 64-sample render:\n${out}")
endif()
message(STATUS "refined view matches: ${out}")
