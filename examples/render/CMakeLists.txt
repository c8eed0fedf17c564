add_executable(whitted-render main.cpp)
target_link_libraries(whitted-render PRIVATE whitted::image_io whitted_scenes whitted_project_options)
