add_executable(whitted-gallery main.cpp)
target_link_libraries(whitted-gallery PRIVATE whitted::image_io whitted_scenes whitted_project_options)
