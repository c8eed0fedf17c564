if(TARGET whitted::image_io)
    add_subdirectory(render)
    add_subdirectory(gallery)
endif()
