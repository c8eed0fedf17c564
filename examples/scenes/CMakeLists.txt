# The lab scenes, shared by the renderer, the viewer, the tests and the benchmarks. The fixed
# scenes are the scene files here, built into the programs as text (lab_scene_files.hpp,
# generated from them): a scene file's first line, "# name: summary", names it for --help.
# spheres:N is a generator (lab_scenes.hpp). Reading them needs whitted::scene_file (libyaml).
if(NOT TARGET whitted::scene_file)
    message(STATUS "whitted: libyaml not found; the lab scenes, the programs and the tests that use them are not built")
    return()
endif()

# The registry's order: what --help lists, and the order the gallery and the tests take; then
# the files that scenes include and that are not scenes of their own.
set(whitted_lab_scenes lab-demo lab-cone lab-glass lab-full csg)
set(whitted_lab_included_files lab-room)
set(entries "")
foreach(name IN LISTS whitted_lab_scenes whitted_lab_included_files)
    if(name IN_LIST whitted_lab_scenes)
        set(listed true)
    else()
        set(listed false)
    endif()
    set(file ${CMAKE_CURRENT_SOURCE_DIR}/${name}.yaml)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
    file(READ ${file} text)
    if(NOT text MATCHES "^# ${name}: ([^\n]*)")
        message(FATAL_ERROR "${file}: the first line must be '# ${name}: <summary>'")
    endif()
    string(REGEX REPLACE "\\.$" "" summary "${CMAKE_MATCH_1}")  # --help lists phrases
    string(REPLACE "\\" "\\\\" summary "${summary}")
    string(REPLACE "\"" "\\\"" summary "${summary}")
    string(FIND "${text}" ")yaml\"" delimiter_inside)
    if(NOT delimiter_inside EQUAL -1)
        message(FATAL_ERROR "${file}: contains ')yaml\"', which ends the raw string it is embedded in")
    endif()
    string(APPEND entries "    {\"${name}\", \"${summary}\", ${listed}, R\"yaml(${text})yaml\"},\n")
endforeach()
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
configure_file(lab_scene_files.hpp.in ${generated}/scenes/lab_scene_files.hpp @ONLY)
set(WHITTED_SCENES_GENERATED_DIR ${generated} PARENT_SCOPE)  # for programs built outside CMake's targets

add_library(whitted_scenes INTERFACE)
target_include_directories(whitted_scenes INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${generated})
target_link_libraries(whitted_scenes INTERFACE whitted::whitted whitted::scene_file)
