#pragma once
// Files that are complete or absent: a file is written under a fresh temporary name in its
// destination's directory and renamed over the destination only once every byte is on disk.
// A full disk, a failed write or close, a cancel (a signal) or an exception in between leaves
// the destination as it was and no temporary behind; a process killed outright (SIGKILL, a
// crash) leaves its temporary, which the next writer into that directory removes: the name says
// which host and process made it. POSIX (mkstemp, fsync, rename, kill(pid, 0)).

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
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

/// The destination exists and is not a regular file (a device, a FIFO, a socket): refused
/// rather than replaced. Programs report it as bad usage.
class NotARegularFile : public IoError {
public:
    using IoError::IoError;
};

namespace atomic_file_detail {

[[noreturn]] inline void fail(const std::filesystem::path& path, const std::string& why) {
    throw IoError("cannot write '" + path.string() + "': " + why);
}

/// Throws WriteCancelled for `path` if `cancel` is given and raised: the one check of every
/// step of a write (encoding, writing, committing).
inline void throw_if_cancelled(const std::atomic<bool>* cancel, const std::filesystem::path& path) {
    if (cancel && cancel->load(std::memory_order_relaxed)) throw WriteCancelled("cancelled: '" + path.string() + "' was not written");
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

/// What a file that exists but is not a regular file is, for messages.
inline std::string kind_of(std::filesystem::file_type type) {
    switch (type) {
    case std::filesystem::file_type::character: return "a character device";
    case std::filesystem::file_type::block: return "a block device";
    case std::filesystem::file_type::fifo: return "a FIFO";
    case std::filesystem::file_type::socket: return "a socket";
    default: return "a special file";
    }
}

/// This host's name as it goes into a temporary's name: letters, digits and '-' (others become
/// '-'), at most 32 characters; "host" when it has none.
inline std::string host_tag() {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "host";
    std::string tag;
    for (const char* c = name; *c && tag.size() < 32; ++c) {
        const bool plain = (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9');
        tag += plain ? *c : '-';
    }
    return tag;
}

/// Every temporary is named ".NAME.whitted-HOST-PID.XXXXXX": a hidden name that no user file has,
/// and that says who made it. This is the part before the pid.
inline std::string temporary_prefix(const std::string& destination_name, const std::string& host) {
    std::string prefix = ".";  // appended, not operator+: GCC 12 warns falsely (-Wrestrict) on "." + s
    prefix += destination_name;
    prefix += ".whitted-";
    prefix += host;
    prefix += '-';
    return prefix;
}

/// The pid in `name` if it is one of this host's temporaries for `destination_name`, else 0.
inline long temporary_owner(std::string_view name, const std::string& prefix) {
    constexpr std::size_t suffix = 7;  // ".XXXXXX"
    if (name.size() <= prefix.size() + suffix || name.substr(0, prefix.size()) != prefix) return 0;
    if (name[name.size() - suffix] != '.') return 0;
    const std::string_view digits = name.substr(prefix.size(), name.size() - suffix - prefix.size());
    if (digits.empty() || digits.size() > 10) return 0;
    long pid = 0;
    for (char c : digits) {
        if (c < '0' || c > '9') return 0;
        pid = pid * 10 + (c - '0');
    }
    return pid;
}

/// Removes the temporaries for `destination_name` in `directory` (named from `prefix`,
/// temporary_prefix's) that this host's processes left
/// when they died (killed before they could remove them). A process that still runs, or whose pid
/// this process may not signal, keeps its file; so does any file of another host (on a shared
/// file system) or of another name. Each directory is looked through once per destination name
/// and process, so a range of frames does not list a big directory once per frame.
inline void remove_stale_temporaries(const std::filesystem::path& directory, const std::string& destination_name,
                                     const std::string& prefix) {
    namespace fs = std::filesystem;
    static std::mutex mutex;
    static std::set<std::string> looked_through;
    const std::string key = (directory / destination_name).native();
    {
        const std::lock_guard lock(mutex);
        if (!looked_through.insert(key).second) return;
    }
    std::error_code ec;
    for (fs::directory_iterator it(directory, ec), end; !ec && it != end; it.increment(ec)) {
        const long pid = temporary_owner(it->path().filename().native(), prefix);
        if (pid <= 0 || pid == long(::getpid())) continue;
        if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to judge
        std::error_code type_error;
        if (it->is_regular_file(type_error)) ::unlink(it->path().c_str());
    }
}

/// The temporaries of the AtomicFiles alive in this process, with their destinations; once
/// abandoned (abandon_files_in_flight), no AtomicFile commits.
struct InFlight {
    std::mutex mutex;
    std::vector<std::pair<std::string, std::string>> files;  ///< temporary, destination
    bool abandoned = false;
};
inline InFlight& in_flight() {
    static InFlight files;
    return files;
}

}  // namespace atomic_file_detail

/// Removes the temporary of every AtomicFile alive in this process and returns their
/// destinations; no AtomicFile commits after it (commit() throws WriteCancelled). For a
/// program's last resort before it ends without unwinding (std::_Exit after a signal that an
/// encoder it cannot interrupt kept it from answering), so that it leaves nothing behind.
inline std::vector<std::filesystem::path> abandon_files_in_flight() {
    atomic_file_detail::InFlight& in_flight = atomic_file_detail::in_flight();
    const std::lock_guard lock(in_flight.mutex);
    in_flight.abandoned = true;
    std::vector<std::filesystem::path> destinations;
    for (const auto& [temporary, destination] : in_flight.files) {
        ::unlink(temporary.c_str());
        destinations.emplace_back(destination);
    }
    in_flight.files.clear();
    return destinations;
}

/// The file at `destination`, being written. Constructing it checks that the destination can
/// be written — its directory exists and takes a new file, the destination is not a directory —
/// by creating the temporary file, so a program can check before hours of work. commit()
/// makes the written bytes the destination's content at once; the destructor of an uncommitted
/// file removes the temporary. Concurrent writers of one destination never share a temporary:
/// the last to commit wins, with a complete file. A destination that exists and is not a
/// regular file (a device, a FIFO, a socket, directly or through links) is refused.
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
        // A device, FIFO or socket is not replaced by a regular file (nor written into).
        if (fs::exists(target_status) && !fs::is_regular_file(target_status))
            throw NotARegularFile("cannot write '" + destination.string() + "': it is " + kind_of(target_status.type()) +
                                  (target_ == destination ? "" : " ('" + target_.string() + "')") + ", not a regular file");
        const std::string destination_name = target_.filename().native();
        const std::string prefix = temporary_prefix(destination_name, host_tag());
        remove_stale_temporaries(directory, destination_name, prefix);
        const std::string hidden = prefix + std::to_string(::getpid()) + ".XXXXXX";  // mkstemp fills in the X's
        const std::string name = (directory / hidden).native();
        std::vector<char> buffer(name.begin(), name.end());
        buffer.push_back('\0');
        fd_ = ::mkostemp(buffer.data(), O_CLOEXEC);
        if (fd_ < 0) fail_errno(destination, "cannot create a file in its directory", errno);
        temporary_ = buffer.data();
        {
            InFlight& files = in_flight();
            const std::lock_guard lock(files.mutex);
            files.files.emplace_back(temporary_.native(), destination.native());
        }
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
        {
            // The rename and the record's removal at once: a program abandoning its files
            // either finds this one's temporary or none, never a half-committed one.
            InFlight& files = in_flight();
            std::unique_lock lock(files.mutex);
            if (files.abandoned) {
                lock.unlock();
                discard();
                throw WriteCancelled("cancelled: '" + target_.string() + "' was not written");
            }
            if (::rename(temporary_.c_str(), target_.c_str()) != 0) {
                lock.unlock();
                abandon("rename failed");
            }
            forget_temporary(files);
        }
        const int dir = ::open(directory_of(target_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (dir >= 0) {
            ::fsync(dir);  // best effort: some file systems refuse fsync on directories
            ::close(dir);
        }
    }

    /// Gives up the file: the temporary is removed now (as the destructor would), the
    /// destination untouched. Nothing may be written after it.
    void discard() noexcept {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
        if (temporary_.empty()) return;
        atomic_file_detail::InFlight& files = atomic_file_detail::in_flight();
        const std::lock_guard lock(files.mutex);
        ::unlink(temporary_.c_str());
        forget_temporary(files);
    }

    /// The file that commit() replaces (symbolic links followed).
    const std::filesystem::path& target() const { return target_; }
    /// Where the bytes go until commit() (empty once committed or discarded).
    const std::filesystem::path& temporary() const { return temporary_; }

private:
    static std::filesystem::path directory_of(const std::filesystem::path& file) {
        return file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
    }

    /// Drops the temporary's record (under `files`' lock) and its name.
    void forget_temporary(atomic_file_detail::InFlight& files) noexcept {
        const auto it = std::find_if(files.files.begin(), files.files.end(), [&](const auto& f) { return f.first == temporary_.native(); });
        if (it != files.files.end()) files.files.erase(it);
        temporary_.clear();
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
            atomic_file_detail::throw_if_cancelled(cancel, target_);
        }
    }

    std::filesystem::path target_;
    std::filesystem::path temporary_;
    int fd_ = -1;
};

}  // namespace whitted
