# Finds Imath (OpenEXR's and OpenImageIO's dependency) around a defect of Debian 12's CMake
# files for it: its exported targets include its Python bindings, whose library ships in
# python3-imath; without that package every configure prints "The imported target
# Imath::PyImath_Python3_11 references the file ... but this file does not exist", which
# newcomers take for an error. whitted never links the bindings. Imath is found here with status
# messages muted for that one call; when OpenEXR's or OpenImageIO's config asks for Imath again,
# its targets exist already and the check is not repeated. Other messages (warnings, errors)
# still show.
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
