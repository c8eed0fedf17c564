# Counting allocations replaces the global operator new, which the sanitizers also replace: the
# counter exists only in builds without them (release, debug).
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    add_library(whitted_allocation_counter STATIC allocation_counter.cpp)
    target_include_directories(whitted_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(whitted_allocation_counter INTERFACE WHITTED_COUNT_ALLOCATIONS)
    # Warnings only, no -march=native: the programs' builds for each x86-64 level link it too.
    target_link_libraries(whitted_allocation_counter PRIVATE whitted_warnings)
    target_compile_features(whitted_allocation_counter PRIVATE cxx_std_20)
endif()
