#pragma once
// A test process's scratch directory, removed when the process ends (ctest runs each test case
// in a process of its own, and a directory per process left behind piles up in /tmp).

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace test {

/// `name` in the process's scratch directory (made on first use, removed at exit).
inline std::filesystem::path scratch(const std::string& name = {}) {
    class Directory {
    public:
        Directory() : path_(std::filesystem::temp_directory_path() / ("whitted-io-tests-" + std::to_string(::getpid()))) {
            std::filesystem::create_directories(path_);
        }
        ~Directory() {
            std::error_code ignored;
            std::filesystem::remove_all(path_, ignored);
        }
        Directory(const Directory&) = delete;
        Directory& operator=(const Directory&) = delete;
        const std::filesystem::path& path() const { return path_; }

    private:
        std::filesystem::path path_;
    };
    static const Directory directory;
    return name.empty() ? directory.path() : directory.path() / name;
}

}  // namespace test
