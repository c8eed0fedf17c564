if(TARGET whitted::image_io)
    add_subdirectory(render)
endif()
