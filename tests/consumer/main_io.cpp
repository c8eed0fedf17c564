// Links whitted::image_io from the installed package and writes an image.
#include <whitted/io/image_io.hpp>

#include <filesystem>

int main(int argc, char** argv) {
    if (argc < 2) return 2;
    whitted::Image image(4, 4);
    image.at(1, 1) = {1.0f, 0.5f, 0.25f};
    whitted::write_image(image, argv[1]);
    return std::filesystem::exists(argv[1]) ? 0 : 1;
}
