// The image formats beyond EXR and PNG, through OpenImageIO, as a module that the programs load
// only when a file asks for such a format (examples/common/image_formats.hpp): OpenImageIO's
// dependencies cost a program 0.2-0.6 s and 130 MB to start, which a render to EXR or PNG need
// not pay. Image textures are read through it too.
#include <whitted/io/image_io.hpp>
#include <whitted/io/image_texture.hpp>

// The entry's number changes with ImageFormats' layout, so that a program never calls a module
// built for another one (v2: encode takes the cancel flag).

extern "C" __attribute__((visibility("default"))) const whitted::ImageFormats* whitted_image_formats_v2() {
    static const whitted::ImageFormats formats = whitted::openimageio_formats();
    return &formats;
}

extern "C" __attribute__((visibility("default"))) whitted::TextureReader whitted_image_textures_v1() { return &whitted::read_image_texture; }
