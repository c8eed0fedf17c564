# Finds OpenImageIO and works around two defects of Debian 12's CMake files for it:
#
# 1. Imath's exported targets (OpenImageIO's find_dependency) include its Python bindings,
#    whose library ships in python3-imath; without that package every configure prints
#    "The imported target Imath::PyImath_Python3_11 references the file ... but this file does
#    not exist", which newcomers take for an error. whitted never links the bindings. Imath is
#    found first here with status messages muted for that one call; when OpenImageIO's config
#    asks for Imath again, its targets exist already and the check is not repeated. Other
#    messages (warnings, errors) still show.
# 2. The exported OpenImageIO target lists /usr/include/opencv4 as an include directory
#    although it exists only with libopencv-dev; CMake then refuses to generate. The entry is
#    dropped when the directory is missing.
if(NOT TARGET OpenImageIO::OpenImageIO)
    if(NOT TARGET Imath::Imath)
        if(DEFINED CMAKE_MESSAGE_LOG_LEVEL)
            set(_whitted_saved_log_level "${CMAKE_MESSAGE_LOG_LEVEL}")
        endif()
        set(CMAKE_MESSAGE_LOG_LEVEL NOTICE)
        find_package(Imath CONFIG QUIET)
        if(DEFINED _whitted_saved_log_level)
            set(CMAKE_MESSAGE_LOG_LEVEL "${_whitted_saved_log_level}")
            unset(_whitted_saved_log_level)
        else()
            unset(CMAKE_MESSAGE_LOG_LEVEL)
        endif()
    endif()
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
