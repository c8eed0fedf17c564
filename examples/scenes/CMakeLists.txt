# The lab scenes, shared by the renderer, the viewer, the tests and the benchmarks.
add_library(whitted_scenes INTERFACE)
target_include_directories(whitted_scenes INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(whitted_scenes INTERFACE whitted::whitted)
