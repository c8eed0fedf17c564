# The README's library example, built in the tree as whitted-hello (tests/consumer builds the
# same file against the installed package, and tests that the README shows it verbatim).
add_executable(whitted-hello hello.cpp)
target_link_libraries(whitted-hello PRIVATE whitted::image_io whitted_project_options)
