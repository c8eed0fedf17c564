find_package(SDL2 QUIET)
if(NOT SDL2_FOUND)
    message(STATUS "whitted: SDL2 not found; whitted-viewer is not built (install libsdl2-dev)")
    return()
endif()
set(libraries SDL2::SDL2 whitted::image_files whitted_scenes whitted_command_line)
set(definitions "")
if(TARGET whitted_allocation_counter)
    list(APPEND libraries whitted_allocation_counter)  # --frames reports the count
endif()
if(TARGET whitted::embree)
    list(APPEND libraries whitted::embree)
    list(APPEND definitions WHITTED_HAVE_EMBREE)
endif()
whitted_add_program(whitted-viewer DISPATCH ${WHITTED_LANE_DISPATCH} SOURCES main.cpp
    SUMMARY "show a scene in a window, orbit it with the mouse, explain a pixel with a click"
    LIBRARIES ${libraries} DEFINITIONS ${definitions})
