# Finds OpenImageIO and works around two defects of Debian 12's CMake files for it:
#
# 1. Imath's exported targets print that a Python library is missing (WhittedImath.cmake finds
#    Imath first, quietly).
# 2. The exported OpenImageIO target lists /usr/include/opencv4 as an include directory
#    although it exists only with libopencv-dev; CMake then refuses to generate. The entry is
#    dropped when the directory is missing.
if(NOT TARGET OpenImageIO::OpenImageIO)
    include("${CMAKE_CURRENT_LIST_DIR}/WhittedImath.cmake")
    find_package(OpenImageIO QUIET)
endif()
if(TARGET OpenImageIO::OpenImageIO)
    get_target_property(_whitted_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
    if(_whitted_oiio_includes)
        set(_whitted_oiio_kept "")
        foreach(_dir IN LISTS _whitted_oiio_includes)
            if(_dir MATCHES "opencv4$" AND NOT EXISTS "${_dir}")
                continue()
            endif()
            list(APPEND _whitted_oiio_kept "${_dir}")
        endforeach()
        set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_whitted_oiio_kept}")
    endif()
endif()
