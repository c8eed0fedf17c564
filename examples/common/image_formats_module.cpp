// The image formats beyond EXR and PNG, through OpenImageIO, as a module that the programs load
// only when a file asks for such a format (examples/common/image_formats.hpp): OpenImageIO's
// dependencies cost a program 0.2-0.6 s and 130 MB to start, which a render to EXR or PNG need
// not pay.
#include <whitted/io/image_io.hpp>

extern "C" __attribute__((visibility("default"))) const whitted::ImageFormats* whitted_image_formats_v1() {
    static const whitted::ImageFormats formats = whitted::openimageio_formats();
    return &formats;
}
