# Every benchmark renders the lab scenes, which are scene files (libyaml reads them).
if(NOT TARGET whitted_scenes)
    message(STATUS "whitted: libyaml not found; the benchmarks are not built")
    return()
endif()
# The speed/accuracy study (bench/tradeoff.sh runs it and adds FLIP); needs only image_io.
if(TARGET whitted::image_io)
    add_executable(whitted-tradeoff tradeoff.cpp)
    target_link_libraries(whitted-tradeoff PRIVATE whitted::image_io whitted_scenes whitted_project_options)
endif()

if(TARGET whitted::embree)
    # Mismatch counts of EmbreeScene against Scene (tests/embree_sweep.hpp's sweeps), for before/after notes.
    add_executable(whitted-embree-exactness embree_exactness.cpp)
    target_link_libraries(whitted-embree-exactness PRIVATE whitted::embree whitted_project_options)
endif()

# lab-full in Tachyon's scene format, for the comparison bench/tachyon.sh runs.
add_executable(whitted-tachyon-scene tachyon_scene.cpp)
target_link_libraries(whitted-tachyon-scene PRIVATE whitted::whitted whitted_scenes whitted_project_options)

find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
    message(STATUS "whitted: Google Benchmark not found; bench/ is not built (install libbenchmark-dev)")
    return()
endif()
add_executable(whitted-bench bench_intersect.cpp bench_frame.cpp bench_noise.cpp)
target_link_libraries(whitted-bench PRIVATE whitted::whitted whitted_scenes benchmark::benchmark_main whitted_project_options)
if(TARGET whitted::embree)
    add_executable(whitted-bench-embree bench_embree.cpp)
    target_link_libraries(whitted-bench-embree PRIVATE whitted::embree whitted_scenes benchmark::benchmark_main whitted_project_options)
endif()
if(TARGET whitted::scene_file)
    add_executable(whitted-bench-scene-file bench_scene_file.cpp)
    target_link_libraries(whitted-bench-scene-file PRIVATE whitted::scene_file benchmark::benchmark_main
        whitted_project_options)
endif()
