if(NOT TARGET whitted::image_io)
    return()
endif()
add_subdirectory(hello)
# The rest show the lab scenes, which are scene files (libyaml reads them).
if(NOT TARGET whitted_scenes)
    return()
endif()
add_subdirectory(gallery)
add_subdirectory(extend)
# The image formats beyond EXR and PNG, through OpenImageIO, in a module the programs load only
# when a file asks for one (common/image_formats.hpp), installed in lib/whitted.
add_library(whitted-image-formats MODULE common/image_formats_module.cpp)
set_target_properties(whitted-image-formats PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)
target_link_libraries(whitted-image-formats PRIVATE whitted::image_io whitted_project_options)
if(WHITTED_INSTALL)
    install(TARGETS whitted-image-formats LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/whitted)
endif()
# Where a program finds it: from its installed place (bin, or libexec/whitted for the builds of
# each x86-64 level), else where this build put it.
file(RELATIVE_PATH formats_from_bin ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/whitted)
file(RELATIVE_PATH formats_from_libexec ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBEXECDIR}/whitted
    ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/whitted)
add_library(whitted_program_image_formats INTERFACE)
target_link_libraries(whitted_program_image_formats INTERFACE whitted::image_files ${CMAKE_DL_LIBS})
target_compile_definitions(whitted_program_image_formats INTERFACE
    WHITTED_IMAGE_FORMATS_FROM_BIN="${formats_from_bin}" WHITTED_IMAGE_FORMATS_FROM_LIBEXEC="${formats_from_libexec}"
    WHITTED_IMAGE_FORMATS_BUILT="$<TARGET_FILE:whitted-image-formats>")
add_dependencies(whitted_program_image_formats whitted-image-formats)

# The programs' command line: Debian's libcli11-dev (header-only).
find_package(CLI11 2 CONFIG QUIET)
if(TARGET CLI11::CLI11)
    add_library(whitted_command_line INTERFACE)
    # --scene FILE.yaml, whose image textures are read through the image formats' module
    target_link_libraries(whitted_command_line INTERFACE CLI11::CLI11 whitted::scene_file whitted_program_image_formats)
    # GCC 12 reports a false -Wrestrict in std::string's operator+ as inlined into CLI11's help
    # formatter (GCC bug 105651, fixed in 13); it points into libstdc++, so no pragma reaches it.
    target_compile_options(whitted_command_line INTERFACE
        $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
    add_subdirectory(render)
    add_subdirectory(viewer)
else()
    message(STATUS "whitted: CLI11 not found; whitted-render and whitted-viewer are not built "
                   "(install libcli11-dev, or run scripts/setup.sh)")
endif()
