# whitted-render's command line: every bad input is a one-line error, a non-zero exit, and no
# output file.
set(render $<TARGET_FILE:whitted-render>)
set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${scratch})

function(expect_failure name pattern)
    add_test(NAME "cli: ${name}"
        COMMAND ${CMAKE_COMMAND} -DPATTERN=${pattern} -DOUT=${scratch}/never.png
            -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake -- ${ARGN})
endfunction()

expect_failure("unknown flag is rejected" "unknown flag '--bogus'" ${render} --bogus --out ${scratch}/never.png)
expect_failure("unknown scene is rejected" "unknown scene 'nope'" ${render} --scene nope --out ${scratch}/never.png)
expect_failure("non-numeric width is rejected" "--width: 'wide' is not a valid number" ${render} --width wide --out ${scratch}/never.png)
expect_failure("zero height is rejected" "image size must lie" ${render} --height 0 --out ${scratch}/never.png)
expect_failure("missing value is rejected" "--max-depth: missing value" ${render} --out ${scratch}/never.png --max-depth)
expect_failure("negative contribution is rejected" "min_contribution must lie" ${render} --min-contribution -1 --out ${scratch}/never.png)
expect_failure("unknown fresnel model is rejected" "--fresnel: 'fancy' is not one of" ${render} --fresnel fancy --out ${scratch}/never.png)
expect_failure("unknown accel is rejected" "--accel: 'kd' is not one of" ${render} --accel kd --out ${scratch}/never.png)
expect_failure("a malformed spheres:N is rejected" "N must be a whole number" ${render} --scene spheres:lots --out ${scratch}/never.png)
expect_failure("unknown preset is rejected" "unknown preset 'fast'" ${render} --preset fast --out ${scratch}/never.png)
expect_failure("missing output is rejected" "--out FILE is required" ${render} --scene lab-demo)
expect_failure("unwritable directory is reported" "cannot write" ${render} --width 8 --height 8 --out /nonexistent-dir/never.png)
expect_failure("unknown extension is reported" "no image format" ${render} --width 8 --height 8 --out ${scratch}/never.unknownext)

add_test(NAME "cli: help lists scenes and flags" COMMAND ${render} --help)
set_tests_properties("cli: help lists scenes and flags" PROPERTIES PASS_REGULAR_EXPRESSION "lab-demo.*--max-depth|--max-depth.*lab-demo")

add_test(NAME "cli: renders exr and png"
    COMMAND ${CMAKE_COMMAND} -DRENDER=${render} -DOUT_DIR=${scratch} -P ${CMAKE_CURRENT_SOURCE_DIR}/render_outputs.cmake)
