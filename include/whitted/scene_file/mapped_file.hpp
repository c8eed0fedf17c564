#pragma once
// A regular file's bytes, read-only: mapped where the system can map files (POSIX), read into
// memory elsewhere. A binary particle set of millions of spheres is then read where it lies,
// without a copy of it in the process.

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#if __has_include(<sys/mman.h>) && __has_include(<fcntl.h>) && __has_include(<unistd.h>)
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#define WHITTED_MAPPED_FILE_POSIX 1
#endif

namespace whitted::scene_file {

/// Why a file could not be read, in words for a message ("no such file", "is a directory").
struct FileAccessError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class MappedFile {
public:
    MappedFile() = default;
    /// Maps (or reads) `path`; refuses what is not a regular file (a device or a pipe could be
    /// read for ever) with FileAccessError.
    explicit MappedFile(const std::filesystem::path& path) {
        std::error_code ec;
        const auto status = std::filesystem::status(path, ec);
        if (ec || !std::filesystem::exists(status)) throw FileAccessError("no such file");
        if (std::filesystem::is_directory(status)) throw FileAccessError("is a directory, not a file");
        if (!std::filesystem::is_regular_file(status)) throw FileAccessError("is not a regular file");
#if defined(WHITTED_MAPPED_FILE_POSIX)
        const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0) throw FileAccessError("cannot be opened");
        struct stat st {};
        if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {  // the file as opened, not as named
            ::close(fd);
            throw FileAccessError("is not a regular file");
        }
        size_ = std::size_t(st.st_size);
        if (size_ > 0) {
            void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
            if (p == MAP_FAILED) {
                ::close(fd);
                throw FileAccessError("cannot be mapped into memory");
            }
            map_ = p;
            data_ = static_cast<const std::byte*>(p);
        }
        ::close(fd);
#else
        std::FILE* f = std::fopen(path.string().c_str(), "rb");
        if (!f) throw FileAccessError("cannot be opened");
        std::byte chunk[1 << 16];
        for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, f)) > 0;) copy_.insert(copy_.end(), chunk, chunk + n);
        const bool failed = std::ferror(f) != 0;
        std::fclose(f);
        if (failed) throw FileAccessError("cannot be read");
        data_ = copy_.data();
        size_ = copy_.size();
#endif
    }
    /// Bytes held in memory (a file that a program keeps itself, a test's).
    static MappedFile from_bytes(std::string_view bytes) {
        MappedFile f;
        const auto* b = reinterpret_cast<const std::byte*>(bytes.data());
        f.copy_.assign(b, b + bytes.size());
        f.data_ = f.copy_.data();
        f.size_ = f.copy_.size();
        return f;
    }

    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    MappedFile(MappedFile&& other) noexcept { swap(other); }
    MappedFile& operator=(MappedFile&& other) noexcept {
        MappedFile(std::move(other)).swap(*this);
        return *this;
    }
    ~MappedFile() {
#if defined(WHITTED_MAPPED_FILE_POSIX)
        if (map_) ::munmap(map_, size_);
#endif
    }

    std::span<const std::byte> bytes() const { return {data_, size_}; }

private:
    void swap(MappedFile& other) noexcept {
        std::swap(data_, other.data_);
        std::swap(size_, other.size_);
        std::swap(map_, other.map_);
        copy_.swap(other.copy_);
    }

    const std::byte* data_ = nullptr;
    std::size_t size_ = 0;
    void* map_ = nullptr;           ///< the mapping to release (POSIX)
    std::vector<std::byte> copy_;  ///< the bytes read (elsewhere)
};

}  // namespace whitted::scene_file
