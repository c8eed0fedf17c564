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

expect_failure("unknown flag is rejected" 2 "--bogus is not a flag" ${render} --bogus --out ${scratch}/never.png)
expect_failure("a misspelt flag is rejected with the flag meant" 2 "--widht is not a flag (did you mean --width?)" ${render} --widht 3 --out ${scratch}/never.png)
expect_failure("a misspelt flag with = is rejected with the flag meant" 2 "--max-dept is not a flag (did you mean --max-depth?)" ${render} --max-dept=3 --out ${scratch}/never.png)
expect_failure("unknown scene is a usage error naming the flag" 2 "--scene: unknown scene 'nope'" ${render} --scene nope --out ${scratch}/never.png)
expect_failure("non-numeric width is rejected" 2 "--width: 'wide' is not a whole number in decimal" ${render} --width wide --out ${scratch}/never.png)
expect_failure("a width in hexadecimal is rejected, not read as 16" 2 "--width: '0x10' is not a whole number in decimal" ${render} --width 0x10 --out ${scratch}/never.png)
expect_failure("a sample count in exponent form is rejected" 2 "'1e2' is not a whole number in decimal" ${render} --spp 1e2 --out ${scratch}/never.png)
expect_failure("zero height is rejected" 2 "image size must lie" ${render} --height 0 --out ${scratch}/never.png)
expect_failure("missing value is rejected" 2 "--max-depth: 1 required INT missing" ${render} --out ${scratch}/never.png --max-depth)
expect_failure("negative contribution is rejected" 2 "min_contribution must lie" ${render} --min-contribution -1 --out ${scratch}/never.png)
expect_failure("unknown fresnel model is rejected" 2 "--fresnel: fancy not in {none,schlick,exact}" ${render} --fresnel fancy --out ${scratch}/never.png)
expect_failure("unknown accel is rejected" 2 "--accel: kd not in {auto,brute,embree}" ${render} --accel kd --out ${scratch}/never.png)
expect_failure("a malformed spheres:N is a usage error naming the flag" 2 "--scene: scene 'spheres:abc': N must be a whole number" ${render} --scene spheres:abc --out ${scratch}/never.png)
expect_failure("unknown preset is rejected" 2 "--preset: fast not in {realtime,balanced,reference}" ${render} --preset fast --out ${scratch}/never.png)
expect_failure("missing output is rejected" 2 "--out FILE is required" ${render} --scene lab-demo)
expect_failure("a non-finite yaw is a usage error naming the flag" 2 "--yaw: 'nan' is not a finite number" ${render} --yaw nan --out ${scratch}/never.png)
expect_failure("an infinite distance is a usage error naming the flag" 2 "--distance: 'inf' is not a finite number" ${render} --distance inf --out ${scratch}/never.png)
expect_failure("a non-finite time is a usage error naming the flag" 2 "--time: '-inf' is not a finite number" ${render} --time -inf --out ${scratch}/never.png)
# Output problems are found before rendering: each of these would render for hours (a 16384²
# reference image, 64 samples per pixel), so a late check shows as a timeout.
set(hours --preset reference --width 16384 --height 16384)
expect_failure("a missing output directory is reported before rendering" 1 "directory '/nonexistent-dir' does not exist" ${render} ${hours} --out /nonexistent-dir/never.png)
expect_failure("an unknown extension is a usage error, reported before rendering" 2 "no image format for extension '.unknownext'" ${render} ${hours} --out ${scratch}/never.unknownext)
expect_failure("an output that is a directory is reported before rendering" 1 "it is a directory" ${render} ${hours} --out ${scratch}/a-directory.png)
file(MAKE_DIRECTORY ${scratch}/a-directory.png)
# A device, a FIFO (which would block the write forever) or a link to either is refused, not replaced.
file(REMOVE ${scratch}/a-fifo.png ${scratch}/null.exr)
execute_process(COMMAND mkfifo ${scratch}/a-fifo.png COMMAND_ERROR_IS_FATAL ANY)
file(CREATE_LINK /dev/null ${scratch}/null.exr SYMBOLIC)
expect_failure("an output that is a FIFO is bad usage, reported before rendering" 2 "--out: cannot write '${scratch}/a-fifo.png': it is a FIFO, not a regular file" ${render} ${hours} --out ${scratch}/a-fifo.png)
expect_failure("an output that links to a device is bad usage, reported before rendering" 2 "it is a character device ('/dev/null'), not a regular file" ${render} ${hours} --out ${scratch}/null.exr)
foreach(test IN ITEMS "a missing output directory is reported before rendering" "an unknown extension is a usage error, reported before rendering"
        "an output that is a directory is reported before rendering" "an output that is a FIFO is bad usage, reported before rendering"
        "an output that links to a device is bad usage, reported before rendering")
    set_tests_properties("cli: ${test}" PROPERTIES TIMEOUT 60)
endforeach()

whitted_program_says_who_it_is(cli whitted-render ${render} balanced 4 exact)

expect_failure("a frame range needs a frame number field in --out" 2 "--out: with --frame-range the file name needs a frame number field" ${render} --frame-range 0:3 --out ${scratch}/never.png)
expect_failure("a frame number field may appear only once" 2 "needs exactly one frame number field" ${render} --frame-range 0:3 --out ${scratch}/never%d-%d.png)
expect_failure("a frame range must run forwards" 2 "--frame-range: need 0 <= A <= B" ${render} --frame-range 5:2 --out ${scratch}/never%d.png)
expect_failure("a frame range step must be positive" 2 "--frame-range: STEP must be at least 1" ${render} --frame-range 0:5:0 --out ${scratch}/never%d.png)
expect_failure("a malformed frame range is rejected" 2 "--frame-range: '1-5' is not A:B or A:B:STEP" ${render} --frame-range 1-5 --out ${scratch}/never%d.png)
expect_failure("--time and --frame-range exclude each other" 2 "--time: not with --frame-range" ${render} --time 1 --frame-range 0:1 --out ${scratch}/never%d.png)
expect_failure("--skip-existing needs a frame range" 2 "--skip-existing: only with --frame-range" ${render} --skip-existing --out ${scratch}/never.png)
expect_failure("a region must lie inside the image" 2 "--region: 600,0,50,10 does not lie inside the 640x480 image" ${render} --region 600,0,50,10 --out ${scratch}/never.exr)
expect_failure("a region needs an EXR output" 2 "--region: the output must be an .exr file" ${render} --region 0,0,8,8 --out ${scratch}/never.png)
expect_failure("a malformed region is rejected" 2 "--region: '1,2,3' is not X,Y,W,H" ${render} --region 1,2,3 --out ${scratch}/never.exr)

find_program(OIIOTOOL oiiotool REQUIRED)
find_program(IINFO iinfo REQUIRED)
find_program(IDIFF idiff REQUIRED)
expect_failure("an explained pixel must lie inside the image" 2 "--explain: pixel 640,0 does not lie inside the 640x480 image" ${render} --explain 640,0)
expect_failure("a malformed explained pixel is rejected" 2 "--explain: '3' is not X,Y" ${render} --explain 3)
expect_failure("--explain renders no image, so takes no --out" 2 "--explain: prints one pixel's ray tree and renders no image; not with --out" ${render} --explain 1,1 --out ${scratch}/never.png)
expect_failure("--explain-format needs --explain" 2 "--explain-format: only with --explain" ${render} --explain-format json --out ${scratch}/never.png)
expect_failure("an unknown explain format is rejected" 2 "--explain-format: xml not in {text,json}" ${render} --explain 1,1 --explain-format xml)
add_test(NAME "cli: an explained pixel's colour is the rendered pixel's, as JSON and as text (tests/cli/explain.sh)"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/explain.sh ${render} ${IDIFF} ${OIIOTOOL} ${CMAKE_CURRENT_BINARY_DIR}/explain)

if(TARGET whitted::scene_file)
    add_test(NAME "cli: scene files render as the built-in scenes, adjust settings, go through Embree, refuse typos (tests/cli/scene_file.sh)"
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scene_file.sh ${render} ${IDIFF} ${PROJECT_SOURCE_DIR}/examples/scenes
            ${CMAKE_CURRENT_BINARY_DIR}/scene-file)
    expect_failure("a scene file with an unknown material names file, line, column and key" 2
        "objects[0].material names no material (defined: none)" ${render} --scene ${CMAKE_CURRENT_SOURCE_DIR}/bad-material.yaml --out ${scratch}/never.png)
    expect_failure("a scene file with a key given twice names both places" 2
        "duplicate-key.yaml:5:3: the key 'max_depth' is given twice in one mapping (first at line 4, column 3)"
        ${render} --scene ${CMAKE_CURRENT_SOURCE_DIR}/duplicate-key.yaml --out ${scratch}/never.png)
    expect_failure("a missing scene file is a usage error naming it" 2 "missing.yaml: no such scene file"
        ${render} --scene ${scratch}/missing.yaml --out ${scratch}/never.png)
endif()

add_test(NAME "cli: frame ranges, regions and progress (tests/cli/frames_and_regions.sh)"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/frames_and_regions.sh ${render} ${IDIFF} ${OIIOTOOL} ${IINFO}
        ${CMAKE_CURRENT_BINARY_DIR}/frames-and-regions)
set_tests_properties("cli: frame ranges, regions and progress (tests/cli/frames_and_regions.sh)" PROPERTIES TIMEOUT 300)

# Writes that cannot lie (tests/cli/safe_writes.sh): a full disk, a signal, concurrent writers,
# a symbolic link, a user's file with the old temporary name.
add_test(NAME "cli: writes are complete or absent (full disk, signals, concurrent writers, links)"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/safe_writes.sh ${render} ${IDIFF} ${CMAKE_CURRENT_BINARY_DIR}/safe-writes)
set_tests_properties("cli: writes are complete or absent (full disk, signals, concurrent writers, links)" PROPERTIES
    TIMEOUT 300 RUN_SERIAL TRUE)

add_test(NAME "cli: help lists scenes and flags" COMMAND ${render} --help)
set_tests_properties("cli: help lists scenes and flags" PROPERTIES PASS_REGULAR_EXPRESSION "lab-demo.*--max-depth|--max-depth.*lab-demo")

add_test(NAME "cli: renders exr and png"
    COMMAND ${CMAKE_COMMAND} -DRENDER=${render} -DOUT_DIR=${scratch} -P ${CMAKE_CURRENT_SOURCE_DIR}/render_outputs.cmake)
