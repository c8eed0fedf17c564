#pragma once
// Files that are complete or absent: a file is written under a fresh temporary name in its
// destination's directory and renamed over the destination only once every byte is on disk.
// A full disk, a failed write or close, a cancel (a signal) or an exception in between leaves
// the destination as it was and no temporary behind. POSIX (mkstemp, fsync, rename).

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace whitted {

/// A file could not be read or written; the message names the file and the reason.
class IoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A write stopped because its cancel flag was raised (SIGINT, SIGTERM, ...); nothing was written.
class WriteCancelled : public IoError {
public:
    using IoError::IoError;
};

namespace atomic_file_detail {

[[noreturn]] inline void fail(const std::filesystem::path& path, const std::string& why) {
    throw IoError("cannot write '" + path.string() + "': " + why);
}

[[noreturn]] inline void fail_errno(const std::filesystem::path& path, const char* step, int error) {
    fail(path, std::string(step) + ": " + std::strerror(error));
}

/// Follows symbolic links at `path` (relative links from their own directory), so that the
/// rename replaces the file a link points to and leaves the link a link.
inline std::filesystem::path resolve_links(std::filesystem::path path) {
    namespace fs = std::filesystem;
    for (int hops = 0; hops < 40; ++hops) {  // SYMLOOP_MAX on Linux
        std::error_code ec;
        if (!fs::is_symlink(fs::symlink_status(path, ec))) return path;
        const fs::path link = fs::read_symlink(path, ec);
        if (ec) fail(path, "cannot read the symbolic link: " + ec.message());
        path = link.is_absolute() ? link : path.parent_path() / link;
    }
    fail(path, "too many levels of symbolic links");
}

/// The process's umask, read without changing it where Linux tells it (/proc/self/status,
/// since 4.7): setting it to read it back would, for a moment, apply to every other thread's
/// new files too.
inline mode_t process_umask() {
    if (std::FILE* status = std::fopen("/proc/self/status", "r")) {
        char line[256];
        unsigned mask = 0;
        bool found = false;
        while (!found && std::fgets(line, sizeof line, status)) found = std::sscanf(line, "Umask: %o", &mask) == 1;
        std::fclose(status);
        if (found) return mode_t(mask);
    }
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return mask;
}

}  // namespace atomic_file_detail

/// The file at `destination`, being written. Constructing it checks that the destination can
/// be written — its directory exists and takes a new file, the destination is not a directory —
/// by creating the temporary file, so a program can check before hours of work. commit()
/// makes the written bytes the destination's content at once; the destructor of an uncommitted
/// file removes the temporary. Concurrent writers of one destination never share a temporary:
/// the last to commit wins, with a complete file.
class AtomicFile {
public:
    explicit AtomicFile(const std::filesystem::path& destination) {
        namespace fs = std::filesystem;
        using namespace atomic_file_detail;
        if (destination.empty() || !destination.has_filename()) fail(destination, "no file name");
        target_ = resolve_links(destination);
        const fs::path directory = directory_of(target_);
        std::error_code ec;
        const fs::file_status directory_status = fs::status(directory, ec);
        if (!fs::exists(directory_status)) fail(destination, "directory '" + directory.string() + "' does not exist");
        if (!fs::is_directory(directory_status)) fail(destination, "'" + directory.string() + "' is not a directory");
        const fs::file_status target_status = fs::status(target_, ec);
        if (fs::is_directory(target_status)) fail(destination, "it is a directory");
        // A hidden name that no user file has: ".NAME.XXXXXX" (mkstemp fills in the X's).
        std::string hidden = ".";  // appended, not operator+: GCC 12 warns falsely (-Wrestrict) on "." + s
        hidden += target_.filename().native();
        hidden += ".XXXXXX";
        const std::string name = (directory / hidden).native();
        std::vector<char> buffer(name.begin(), name.end());
        buffer.push_back('\0');
        fd_ = ::mkostemp(buffer.data(), O_CLOEXEC);
        if (fd_ < 0) fail_errno(destination, "cannot create a file in its directory", errno);
        temporary_ = buffer.data();
        // mkstemp makes the file private (0600); give it the mode the destination has, or that
        // a new file would get (0666 less the umask).
        struct stat existing {};
        mode_t mode = 0;
        if (::stat(target_.c_str(), &existing) == 0) mode = existing.st_mode & 07777;
        else mode = 0666 & ~atomic_file_detail::process_umask();
        if (::fchmod(fd_, mode) != 0) abandon("cannot set the file mode");
    }

    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    ~AtomicFile() { discard(); }

    /// Appends `bytes`; checks `cancel` (if given) between chunks and throws WriteCancelled.
    void write(std::span<const std::byte> bytes, const std::atomic<bool>* cancel = nullptr) {
        using namespace atomic_file_detail;
        constexpr std::size_t chunk = std::size_t(1) << 20;
        while (!bytes.empty()) {
            check_cancel(cancel);
            const ssize_t n = ::write(fd_, bytes.data(), std::min(bytes.size(), chunk));
            if (n < 0) {
                if (errno == EINTR) continue;  // a signal: the flag is checked on the next turn
                abandon("write failed");
            }
            bytes = bytes.subspan(std::size_t(n));
        }
    }

    /// Makes the destination the written file: fsync, close, rename over the destination, fsync
    /// of the directory (so the rename, too, survives a crash). Throws IoError or WriteCancelled,
    /// the destination then untouched.
    void commit(const std::atomic<bool>* cancel = nullptr) {
        using namespace atomic_file_detail;
        check_cancel(cancel);
        if (::fsync(fd_) != 0) abandon("fsync failed");
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0) abandon("close failed");
        check_cancel(cancel);
        if (::rename(temporary_.c_str(), target_.c_str()) != 0) abandon("rename failed");
        temporary_.clear();
        const int dir = ::open(directory_of(target_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (dir >= 0) {
            ::fsync(dir);  // best effort: some file systems refuse fsync on directories
            ::close(dir);
        }
    }

    /// The file that commit() replaces (symbolic links followed).
    const std::filesystem::path& target() const { return target_; }
    /// Where the bytes go until commit() (empty once committed or discarded).
    const std::filesystem::path& temporary() const { return temporary_; }

private:
    static std::filesystem::path directory_of(const std::filesystem::path& file) {
        return file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
    }

    /// Removes the temporary and throws IoError for the failed `step`, with errno's reason.
    [[noreturn]] void abandon(const char* step) {
        const int error = errno;  // before discard() can change it
        discard();
        atomic_file_detail::fail_errno(target_, step, error);
    }

    void check_cancel(const std::atomic<bool>* cancel) {
        if (cancel && cancel->load(std::memory_order_relaxed)) {
            discard();
            throw WriteCancelled("cancelled: '" + target_.string() + "' was not written");
        }
    }

    void discard() noexcept {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
        if (!temporary_.empty()) ::unlink(temporary_.c_str());
        temporary_.clear();
    }

    std::filesystem::path target_;
    std::filesystem::path temporary_;
    int fd_ = -1;
};

}  // namespace whitted
