#include "file_io.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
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

// A temporary file of its own (mkstemp: a fresh name, O_EXCL) in the directory of `path`, with a
// short name so that a path near the length limit still gets one.
struct Temporary {
    std::string name;
    int fd;
};

Temporary make_temporary(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    std::string name = (slash == std::string::npos ? std::string() : path.substr(0, slash + 1)) + ".fxr-XXXXXX";
    const int fd = ::mkstemp(name.data());
    if (fd >= 0) ::fchmod(fd, 0644);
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

} // namespace

bool read_file(const std::string& path, std::string& text, std::string& error) {
    // O_NONBLOCK: opening a FIFO must not wait for a writer; a regular file ignores the flag.
    Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
    if (fd.get() < 0) {
        error = reason(path);
        return false;
    }
    struct stat info {};
    if (::fstat(fd.get(), &info) != 0) {
        error = reason(path);
        return false;
    }
    if (!S_ISREG(info.st_mode)) {
        error = path + ": not a regular file";
        return false;
    }
    text.clear();
    char buffer[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
        if (n < 0) {
            if (errno == EINTR) continue;
            error = reason(path);
            return false;
        }
        if (n == 0) return true;
        text.append(buffer, static_cast<std::size_t>(n));
    }
}

bool write_files_atomic(std::span<const OutputFile> files, std::string& error) {
    for (const OutputFile& file : files) {
        struct stat info {};
        if (::stat(file.path.c_str(), &info) == 0 && !S_ISREG(info.st_mode)) {
            error = file.path + ": not a regular file";
            return false;
        }
    }
    std::vector<std::string> temporaries;
    const auto discard = [&temporaries] {
        for (const std::string& name : temporaries) ::unlink(name.c_str());
    };
    for (const OutputFile& file : files) {
        const Temporary temporary = make_temporary(file.path);
        if (temporary.fd < 0) {
            error = reason(file.path);
            discard();
            return false;
        }
        temporaries.push_back(temporary.name);
        Fd fd(temporary.fd);
        if (!write_all(fd.get(), file.bytes) || !fd.close()) {
            error = reason(file.path);
            discard();
            return false;
        }
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
        if (::rename(temporaries[i].c_str(), files[i].path.c_str()) != 0) {
            error = reason(files[i].path);
            // The files renamed so far are whole; the rest are not written at all.
            for (std::size_t j = i; j < temporaries.size(); ++j) ::unlink(temporaries[j].c_str());
            for (std::size_t j = 0; j < i; ++j) ::unlink(files[j].path.c_str());
            return false;
        }
    }
    return true;
}

bool write_file_atomic(const std::string& path, std::span<const unsigned char> bytes, std::string& error) {
    const OutputFile file{path, {bytes.begin(), bytes.end()}};
    return write_files_atomic({&file, 1}, error);
}

} // namespace fxr::host
