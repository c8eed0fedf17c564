// libFuzzer target for the scene-file loader (tests/fuzz/run.sh builds and runs it).
#include "scene_file_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    whitted::fuzz::run_scene_file_input(data, size);
    return 0;
}
