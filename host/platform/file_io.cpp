#include "file_io.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <new>
#include <ostream>
#include <utility>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fxr::host {
namespace {

// Owns a POSIX file descriptor.
class Fd {
public:
    explicit Fd(int fd) : fd_(fd) {}
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    ~Fd() {
        if (fd_ >= 0) ::close(fd_);
    }
    int get() const { return fd_; }
    // Closes now and reports whether the close succeeded (it can fail on NFS or a full disk).
    bool close() {
        const int fd = fd_;
        fd_ = -1;
        return ::close(fd) == 0;
    }

private:
    int fd_;
};

std::string reason(const std::string& path) { return path + ": " + std::strerror(errno); }

// The directory a new file at `path` is created in: "." for a bare name, "/" at the root.
std::string directory_part(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

// "PATH: cannot create a file in DIR: REASON" (errno's), where the directory refused a new file.
std::string create_refused(const std::string& path) {
    return path + ": cannot create a file in " + directory_part(path) + ": " + std::strerror(errno);
}

// A temporary file of its own (mkstemp: a fresh name, O_EXCL) in the directory of `path`, with a
// short name so that a path near the length limit still gets one.
struct Temporary {
    std::string name;
    int fd;
};

// The process's umask. umask() can only be read by setting it, so it is set back at once; read
// once, before any thread of the program writes a file.
mode_t process_umask() {
    static const mode_t mask = [] {
        const mode_t m = ::umask(0);
        ::umask(m);
        return m;
    }();
    return mask;
}

// The permissions the file at `path` gets: an existing file's own (its rwx bits: replacing a 0600
// file keeps it 0600), else what open(path, O_CREAT, 0666) would give under the umask.
mode_t output_mode(const std::string& path) {
    struct stat info {};
    if (::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode)) return info.st_mode & 0777;
    return 0666 & ~process_umask();
}

// mkstemp makes the file 0600; it gets output_mode before a byte is written.
Temporary make_temporary(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    std::string name = (slash == std::string::npos ? std::string() : path.substr(0, slash + 1)) + ".fxr-XXXXXX";
    const int fd = ::mkstemp(name.data());
    if (fd >= 0) ::fchmod(fd, output_mode(path));
    return {name, fd};
}

bool write_all(int fd, std::span<const unsigned char> bytes) {
    std::size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            if (n == 0) errno = EIO;
            return false;
        }
        written += static_cast<std::size_t>(n);
    }
    return true;
}

}  // namespace

Result<std::string> read_file(const std::string& path) {
    // O_NONBLOCK: opening a FIFO must not wait for a writer; a regular file ignores the flag.
    Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
    if (fd.get() < 0) return fail(reason(path));
    struct stat info {};
    if (::fstat(fd.get(), &info) != 0) return fail(reason(path));
    if (!S_ISREG(info.st_mode)) return fail(path + ": not a regular file");
    // The whole file in one allocation of its size (growing the string as it reads would need up to
    // twice that); a file that grows meanwhile is read to its end all the same.
    std::string text;
    const auto size = static_cast<std::size_t>(info.st_size);
    try {
        text.assign(size, '\0');
    } catch (const std::bad_alloc&) {
        return fail(path + ": out of memory: reading it needs " + megabytes(size));
    }
    std::size_t filled = 0;
    for (;;) {
        char beyond[4096];  // past the size fstat gave: the file grew since
        const bool within = filled < text.size();
        const ssize_t n = within ? ::read(fd.get(), text.data() + filled, text.size() - filled)
                                 : ::read(fd.get(), beyond, sizeof beyond);
        if (n < 0) {
            if (errno == EINTR) continue;
            return fail(reason(path));
        }
        if (n == 0) break;
        if (!within) {
            try {
                text.append(beyond, static_cast<std::size_t>(n));
            } catch (const std::bad_alloc&) {
                text = std::string();  // freed before the message is made
                return fail(path + ": out of memory: reading it needs more than " + megabytes(filled));
            }
        }
        filled += static_cast<std::size_t>(n);
    }
    text.resize(filled);
    return text;
}

std::string megabytes(std::size_t bytes) {
    const std::size_t tenths = (bytes + 50'000) / 100'000;
    return std::to_string(tenths / 10) + "." + std::to_string(tenths % 10) + " MB";
}

Result<> write_files_atomic(std::span<const OutputFile> files, const ReportBeforeRename& report) {
    for (const OutputFile& file : files) {
        struct stat info {};
        if (::stat(file.path.c_str(), &info) == 0 && !S_ISREG(info.st_mode))
            return fail(file.path + ": not a regular file");
    }
    std::vector<std::string> temporaries;
    const auto discard = [&temporaries] {
        for (const std::string& name : temporaries) ::unlink(name.c_str());
    };
    for (const OutputFile& file : files) {
        const Temporary temporary = make_temporary(file.path);
        if (temporary.fd < 0) {
            // The file is written beside its name and renamed: say that it is the directory that
            // refused a new file (/proc, a read-only mount, a missing directory).
            std::string problem = create_refused(file.path);  // errno's, before the unlinks
            discard();
            return fail(std::move(problem));
        }
        temporaries.push_back(temporary.name);
        Fd fd(temporary.fd);
        if (!write_all(fd.get(), file.bytes) || !fd.close()) {
            std::string problem = reason(file.path);
            discard();
            return fail(std::move(problem));
        }
    }
    if (report && !report()) {
        discard();
        return fail(std::string(kReportFailed));
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
        if (::rename(temporaries[i].c_str(), files[i].path.c_str()) != 0) {
            std::string problem = reason(files[i].path);
            // The files renamed so far are whole; the rest are not written at all.
            for (std::size_t j = i; j < temporaries.size(); ++j) ::unlink(temporaries[j].c_str());
            for (std::size_t j = 0; j < i; ++j) ::unlink(files[j].path.c_str());
            return fail(std::move(problem));
        }
    }
    return {};
}

Result<> check_output(const std::string& path) {
    struct stat info {};
    if (::stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode)) return fail(path + ": not a regular file");
    const std::string directory = directory_part(path);
    if (::stat(directory.c_str(), &info) != 0) return fail(create_refused(path));
    if (!S_ISDIR(info.st_mode)) {
        errno = ENOTDIR;
        return fail(create_refused(path));
    }
    if (::access(directory.c_str(), W_OK | X_OK) != 0) return fail(create_refused(path));
    return {};
}

bool same_existing_file(const std::string& output, const std::string& input) {
    struct stat out {
    }, in{};
    return ::stat(output.c_str(), &out) == 0 && ::stat(input.c_str(), &in) == 0 && out.st_dev == in.st_dev &&
           out.st_ino == in.st_ino;
}

Result<> check_not_input(const std::string& output, const std::string& input, std::string_view role) {
    if (!same_existing_file(output, input)) return {};
    return fail("refusing to write " + output + ": it is the " + std::string(role) + " " + input);
}

std::optional<ImageFormat> image_format(std::string_view path) {
    const std::size_t slash = path.rfind('/');
    const std::size_t dot = path.rfind('.');
    if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return std::nullopt;
    std::string extension(path.substr(dot));
    for (char& c : extension) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    if (extension == ".ppm") return ImageFormat::ppm;
    if (extension == ".png") return ImageFormat::png;
    if (extension == ".gif") return ImageFormat::gif;
    return std::nullopt;
}

bool write_files_reporting(std::span<const OutputFile> files, const std::string& report, std::ostream& out,
                           std::ostream& err, std::string_view program, std::string_view what) {
    const Result<> written = write_files_atomic(files, [&] { return static_cast<bool>((out << report).flush()); });
    if (written) return true;
    if (written.error() == kReportFailed) {
        err << program << ": cannot write to standard output (no " << what << " written)\n";
    } else {
        err << program << ": cannot write " << written.error() << "\n";
    }
    return false;
}

Result<> write_file_atomic(const std::string& path, std::span<const unsigned char> bytes) {
    const OutputFile file{path, {bytes.begin(), bytes.end()}};
    return write_files_atomic({&file, 1});
}

}  // namespace fxr::host
