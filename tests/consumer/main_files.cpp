// Links whitted::image_files from the installed package and writes an EXR and a PNG.
#include <whitted/io/image_file.hpp>

#include <filesystem>

int main(int argc, char** argv) {
    if (argc < 2) return 2;
    whitted::Image image(4, 4);
    image.at(1, 1) = {1.0f, 0.5f, 0.25f};
    const std::filesystem::path exr = std::filesystem::path(argv[1]).replace_extension(".exr");
    whitted::ImageFile(exr).write(image);
    whitted::ImageFile(std::filesystem::path(exr).replace_extension(".png")).write(image);
    return std::filesystem::exists(exr) ? 0 : 1;
}
