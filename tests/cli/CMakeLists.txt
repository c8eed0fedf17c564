# whitted-render's command line: every bad input is a one-line error naming the flag or file, exit
# status 2 for bad usage and 1 for a failure at run time, and no output or temporary file.
set(render $<TARGET_FILE:whitted-render>)
set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${scratch})

function(expect_failure name status pattern)
    add_test(NAME "cli: ${name}"
        COMMAND ${CMAKE_COMMAND} -DSTATUS=${status} -DPATTERN=${pattern} -DOUT=${scratch}/never.png
            -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake -- ${ARGN})
endfunction()

expect_failure("unknown flag is rejected" 2 "unknown flag '--bogus'" ${render} --bogus --out ${scratch}/never.png)
expect_failure("unknown scene is a usage error naming the flag" 2 "--scene: unknown scene 'nope'" ${render} --scene nope --out ${scratch}/never.png)
expect_failure("non-numeric width is rejected" 2 "--width: 'wide' is not a valid number" ${render} --width wide --out ${scratch}/never.png)
expect_failure("zero height is rejected" 2 "image size must lie" ${render} --height 0 --out ${scratch}/never.png)
expect_failure("missing value is rejected" 2 "--max-depth: missing value" ${render} --out ${scratch}/never.png --max-depth)
expect_failure("negative contribution is rejected" 2 "min_contribution must lie" ${render} --min-contribution -1 --out ${scratch}/never.png)
expect_failure("unknown fresnel model is rejected" 2 "--fresnel: 'fancy' is not one of" ${render} --fresnel fancy --out ${scratch}/never.png)
expect_failure("unknown accel is rejected" 2 "--accel: 'kd' is not one of" ${render} --accel kd --out ${scratch}/never.png)
expect_failure("a malformed spheres:N is a usage error naming the flag" 2 "--scene: scene 'spheres:abc': N must be a whole number" ${render} --scene spheres:abc --out ${scratch}/never.png)
expect_failure("unknown preset is rejected" 2 "unknown preset 'fast'" ${render} --preset fast --out ${scratch}/never.png)
expect_failure("missing output is rejected" 2 "--out FILE is required" ${render} --scene lab-demo)
expect_failure("a non-finite yaw is a usage error naming the flag" 2 "--yaw: 'nan' is not a finite number" ${render} --yaw nan --out ${scratch}/never.png)
expect_failure("an infinite distance is a usage error naming the flag" 2 "--distance: 'inf' is not a finite number" ${render} --distance inf --out ${scratch}/never.png)
expect_failure("a non-finite time is a usage error naming the flag" 2 "--time: '-inf' is not a finite number" ${render} --time -inf --out ${scratch}/never.png)
# Output problems are found before rendering: each of these would render for hours (a 16384²
# reference image, 64 samples per pixel), so a late check shows as a timeout.
set(hours --preset reference --width 16384 --height 16384)
expect_failure("a missing output directory is reported before rendering" 1 "directory '/nonexistent-dir' does not exist" ${render} ${hours} --out /nonexistent-dir/never.png)
expect_failure("an unknown extension is reported before rendering" 1 "no image format for extension '.unknownext'" ${render} ${hours} --out ${scratch}/never.unknownext)
expect_failure("an output that is a directory is reported before rendering" 1 "it is a directory" ${render} ${hours} --out ${scratch}/a-directory.png)
file(MAKE_DIRECTORY ${scratch}/a-directory.png)
foreach(test IN ITEMS "a missing output directory is reported before rendering" "an unknown extension is reported before rendering"
        "an output that is a directory is reported before rendering")
    set_tests_properties("cli: ${test}" PROPERTIES TIMEOUT 60)
endforeach()

add_test(NAME "cli: --version prints the package version" COMMAND ${render} --version)
set_tests_properties("cli: --version prints the package version" PROPERTIES
    PASS_REGULAR_EXPRESSION "^whitted-render ${PROJECT_VERSION}\n$")
add_test(NAME "cli: --help shows the balanced preset's defaults, which the renderer starts from" COMMAND ${render} --help)
set_tests_properties("cli: --help shows the balanced preset's defaults, which the renderer starts from" PROPERTIES
    PASS_REGULAR_EXPRESSION "--spp N [^\n]*\\(default 4\\).*--fresnel [^\n]*\\(default exact\\)")

# Writes that cannot lie (tests/cli/safe_writes.sh): a full disk, a signal, concurrent writers,
# a symbolic link, a user's file with the old temporary name.
find_program(IDIFF idiff REQUIRED)
add_test(NAME "cli: writes are complete or absent (full disk, signals, concurrent writers, links)"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/safe_writes.sh ${render} ${IDIFF} ${CMAKE_CURRENT_BINARY_DIR}/safe-writes)
set_tests_properties("cli: writes are complete or absent (full disk, signals, concurrent writers, links)" PROPERTIES
    TIMEOUT 300 RUN_SERIAL TRUE)

add_test(NAME "cli: help lists scenes and flags" COMMAND ${render} --help)
set_tests_properties("cli: help lists scenes and flags" PROPERTIES PASS_REGULAR_EXPRESSION "lab-demo.*--max-depth|--max-depth.*lab-demo")

add_test(NAME "cli: renders exr and png"
    COMMAND ${CMAKE_COMMAND} -DRENDER=${render} -DOUT_DIR=${scratch} -P ${CMAKE_CURRENT_SOURCE_DIR}/render_outputs.cmake)
