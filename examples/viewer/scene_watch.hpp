#pragma once
// Live reload: the viewer watches its scene file and reads it again when it changes. A file
// that no longer loads leaves the last good scene on screen; its error goes to stderr once and
// stays in the title until the file loads again.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

#include <whitted/scene/scene_description.hpp>
#include <whitted/scene_file/scene_file.hpp>

namespace whitted::viewer {

class SceneFileWatch {
public:
    /// How often the file's time stamp is looked at (one stat call).
    static constexpr std::chrono::milliseconds poll_interval{200};

    SceneFileWatch(std::filesystem::path path, const scene_file::LoadLimits& limits) : path_(std::move(path)), limits_(limits) {
        stamp_ = stamp();
    }

    /// A newly loaded scene when the file changed and loads; null otherwise (unchanged, or an
    /// error, which error() then holds).
    std::shared_ptr<const SceneDescription> poll(std::chrono::steady_clock::time_point now) {
        if (now - last_poll_ < poll_interval) return nullptr;
        last_poll_ = now;
        const Stamp current = stamp();
        if (current == stamp_) return nullptr;
        stamp_ = current;
        try {
            auto loaded = std::make_shared<const SceneDescription>(scene_file::load(path_, limits_).scene);
            error_.clear();
            return loaded;
        } catch (const std::exception& e) {  // SceneFileError, or a shape the builder refuses
            error_ = e.what();
            std::fprintf(stderr, "whitted-viewer: %s (keeping the last good scene)\n", error_.c_str());
        }
        return nullptr;
    }

    /// The last reload's error, empty when the scene shown is the file's.
    const std::string& error() const { return error_; }
    const std::filesystem::path& path() const { return path_; }

private:
    struct Stamp {
        std::filesystem::file_time_type time{};
        std::uintmax_t size = 0;
        bool operator==(const Stamp&) const = default;
    };
    Stamp stamp() const {
        std::error_code ec;
        Stamp s;
        s.time = std::filesystem::last_write_time(path_, ec);
        s.size = ec ? 0 : std::filesystem::file_size(path_, ec);
        return s;
    }

    std::filesystem::path path_;
    scene_file::LoadLimits limits_;
    Stamp stamp_;
    std::chrono::steady_clock::time_point last_poll_{};
    std::string error_;
};

}  // namespace whitted::viewer
