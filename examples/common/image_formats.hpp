#pragma once
// The image formats of the programs: EXR and PNG written by the program itself (OpenEXR,
// libpng); every other format by OpenImageIO in the module whitted-image-formats, loaded the
// first time a file asks for one. The module is looked for beside the program's installed
// place (lib/whitted), then where the build put it.

#include <dlfcn.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <mutex>
#include <string>
#include <system_error>
#include <vector>

#include <whitted/io/image_file.hpp>
#include <whitted/material/textured.hpp>

namespace whitted::cli {

namespace image_formats_detail {

struct Module {
    const ImageFormats* formats = nullptr;
    TextureReader textures = nullptr;
    std::string why;  ///< why it could not be loaded
};

inline std::filesystem::path executable_dir() {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::path() : exe.parent_path();
}

inline const Module& module() {
    static const Module loaded = [] {
        Module m;
        std::vector<std::filesystem::path> candidates;
        const std::filesystem::path here = executable_dir();
#if defined(WHITTED_IMAGE_FORMATS_FROM_BIN) && defined(WHITTED_IMAGE_FORMATS_FROM_LIBEXEC)
        if (!here.empty()) {
            candidates.push_back(here / WHITTED_IMAGE_FORMATS_FROM_BIN / "whitted-image-formats.so");
            candidates.push_back(here / WHITTED_IMAGE_FORMATS_FROM_LIBEXEC / "whitted-image-formats.so");
        }
#endif
#if defined(WHITTED_IMAGE_FORMATS_BUILT)
        candidates.emplace_back(WHITTED_IMAGE_FORMATS_BUILT);
#endif
        for (const std::filesystem::path& path : candidates) {
            std::error_code ec;
            if (!std::filesystem::is_regular_file(path, ec)) continue;
            void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
            if (!handle) {
                const char* error = ::dlerror();
                m.why = error ? error : "cannot be loaded";
                continue;
            }
            using Entry = const ImageFormats* (*)();
            const auto entry = reinterpret_cast<Entry>(::dlsym(handle, "whitted_image_formats_v2"));
            if (!entry) {
                m.why = path.string() + " has no whitted_image_formats_v2";
                continue;
            }
            m.formats = entry();  // the module stays loaded for the process's life
            using TextureEntry = TextureReader (*)();
            if (const auto textures = reinterpret_cast<TextureEntry>(::dlsym(handle, "whitted_image_textures_v1"))) m.textures = textures();
            return m;
        }
        if (m.why.empty()) m.why = "whitted-image-formats is not installed";
        return m;
    }();
    return loaded;
}

[[noreturn]] inline void unavailable(const std::filesystem::path& path) {
    throw ImageIoError("cannot write '" + path.string() + "': the format of '" + path.extension().string() +
                       "' needs OpenImageIO, which this program could not load (" + module().why + "); .exr and .png need nothing");
}

inline std::vector<std::byte> encode(const Image& image, const std::filesystem::path& path, const PictureWindow& window,
                                     const Provenance* provenance, const std::atomic<bool>* cancel) {
    if (!module().formats) unavailable(path);
    return module().formats->encode(image, path, window, provenance, cancel);
}

inline bool has_windows(const std::filesystem::path& path) {
    if (!module().formats) unavailable(path);
    return module().formats->has_windows(path);
}

inline std::shared_ptr<const ColourTexture> read_texture(const std::filesystem::path& path, TextureEncoding encoding, TextureWrap wrap) {
    if (!module().textures)
        throw TextureImageError("cannot read texture '" + path.string() + "': image textures need OpenImageIO, which this program could not load (" +
                                (module().why.empty() ? std::string("its module has no texture reader") : module().why) + ")");
    return module().textures(path, encoding, wrap);
}

}  // namespace image_formats_detail

/// Image textures for scene files' `image` materials, read by OpenImageIO in the same module
/// (loaded the first time a scene names one).
inline TextureReader texture_reader() { return &image_formats_detail::read_texture; }

/// Every format the programs write: EXR and PNG at once, the others when first asked for.
inline ImageFormats image_formats() { return {&image_formats_detail::encode, &image_formats_detail::has_windows}; }

}  // namespace whitted::cli
