find_package(Catch2 2 REQUIRED)
include(Catch)

# Core tests: no dependency beyond the core headers.
add_executable(whitted-tests
    test_main_helpers.hpp
    test_vec_transform.cpp
    test_quadratic.cpp
    test_sphere.cpp
    test_plane.cpp
    test_camera.cpp
    test_scene.cpp
    test_integrator.cpp
    test_noise.cpp
    test_materials.cpp
    test_cone.cpp
    test_csg.cpp
    test_refraction.cpp
    test_accuracy.cpp
    test_packet.cpp
    test_frame_budget.cpp)
target_link_libraries(whitted-tests PRIVATE whitted::whitted whitted_scenes Catch2::Catch2WithMain whitted_project_options)
catch_discover_tests(whitted-tests TEST_PREFIX "core: ")

# The allocation counter exists only in builds without sanitizers (release, debug).
if(TARGET whitted_allocation_counter)
    add_executable(whitted-allocation-tests test_allocations.cpp)
    target_link_libraries(whitted-allocation-tests PRIVATE whitted::whitted whitted_scenes whitted_allocation_counter
        Catch2::Catch2WithMain whitted_project_options)
    catch_discover_tests(whitted-allocation-tests TEST_PREFIX "allocations: ")
endif()

if(TARGET whitted::image_io)
    add_executable(whitted-io-tests test_image_io.cpp)
    target_link_libraries(whitted-io-tests PRIVATE whitted::image_io Catch2::Catch2WithMain whitted_project_options)
    catch_discover_tests(whitted-io-tests TEST_PREFIX "io: ")
endif()

if(TARGET whitted::embree)
    add_executable(whitted-embree-tests test_embree.cpp test_embree_exactness.cpp embree_sweep.hpp)
    target_link_libraries(whitted-embree-tests PRIVATE whitted::embree whitted_scenes Catch2::Catch2WithMain whitted_project_options)
    catch_discover_tests(whitted-embree-tests TEST_PREFIX "embree: ")
endif()

if(TARGET whitted-render)
    add_subdirectory(cli)
endif()
if(TARGET whitted-viewer AND TARGET whitted-render)
    add_subdirectory(viewer)
endif()

# The installed package: install this build into a scratch prefix, then configure and build a
# separate project against it with find_package(whitted CONFIG REQUIRED).
add_test(NAME "install: consumer project builds against the installed package"
    COMMAND ${CMAKE_COMMAND}
        -DBUILD_DIR=${PROJECT_BINARY_DIR}
        -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
        -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-check
        -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
        -DGENERATOR=${CMAKE_GENERATOR}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_install.cmake)
