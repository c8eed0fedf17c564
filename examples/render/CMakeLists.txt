set(libraries whitted_program_image_formats whitted_scenes whitted_command_line)
set(definitions "")
if(TARGET whitted::embree)
    list(APPEND libraries whitted::embree)
    list(APPEND definitions WHITTED_HAVE_EMBREE)
endif()
whitted_add_program(whitted-render DISPATCH ${WHITTED_LANE_DISPATCH} SOURCES main.cpp
    SUMMARY "render a scene to an image file, a region of it, or animation frames"
    LIBRARIES ${libraries} DEFINITIONS ${definitions})
