# Finds what whitted::image_files needs: OpenEXR (with Imath found quietly, WhittedImath.cmake)
# and libpng.
if(NOT TARGET OpenEXR::OpenEXR)
    include("${CMAKE_CURRENT_LIST_DIR}/WhittedImath.cmake")
    find_package(OpenEXR 3 CONFIG QUIET)
endif()
if(NOT TARGET PNG::PNG)
    find_package(PNG QUIET)
endif()
