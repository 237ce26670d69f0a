#include "files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "punchkit/errors.hpp"

namespace punchkit::app {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
    throw IoError("cannot " + what + " '" + path + "': " + std::strerror(err));
}

std::string parent_of(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? std::string(".") : slash == 0 ? std::string("/") : path.substr(0, slash);
}

void write_all(int fd, const std::string& content, const std::string& tmp) {
    std::size_t done = 0;
    while (done < content.size()) {
        const ssize_t w = ::write(fd, content.data() + done, content.size() - done);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) {
            const int err = w < 0 ? errno : EIO;
            ::close(fd);
            ::unlink(tmp.c_str());
            fail("write", tmp, err);
        }
        done += static_cast<std::size_t>(w);
    }
}

}  // namespace

// The permissions a newly created file gets (mkstemp makes 0600): 0666 less the umask, read once (the
// first file is written by the main thread).
static mode_t file_mode() {
    static const mode_t mode = [] {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        return static_cast<mode_t>(0666 & ~mask);
    }();
    return mode;
}

void write_file_atomic(const std::string& path, const std::string& content) {
    std::string tmp = parent_of(path) + "/.punchkit-tmp-XXXXXX";
    const int fd = ::mkstemp(tmp.data());
    if (fd < 0) fail("create a file in", parent_of(path), errno);
    ::fchmod(fd, file_mode());
    write_all(fd, content, tmp);
    if (::fsync(fd) != 0 && errno != EINVAL) {
        const int err = errno;
        ::close(fd);
        ::unlink(tmp.c_str());
        fail("write", path, err);
    }
    if (::close(fd) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        fail("write", path, err);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        fail("write", path, err);
    }
}

std::string read_file_prefix(const std::string& path, std::size_t max_bytes, const char* option, const std::string& shown) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw InvalidParameter(option, shown, std::string("a readable file (") + std::strerror(errno) + ")");
    std::string text;  // grown as read: a limit of hundreds of MB must not be allocated (and zeroed) up front
    char chunk[65536];
    std::size_t got = 0;
    while (text.size() <= max_bytes && (got = std::fread(chunk, 1, sizeof chunk, f)) > 0)
        text.append(chunk, std::min(got, max_bytes + 1 - text.size()));
    const bool bad = std::ferror(f);
    std::fclose(f);
    if (bad) throw InvalidParameter(option, shown, "a readable file (reading failed; a directory?)");
    return text;
}

OutputDir::OutputDir(const std::string& path, const char* option) : path_(path.empty() ? "." : path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path_, ec);
    if (fs::exists(st) && !fs::is_directory(st)) throw InvalidParameter(option, path_, "a directory (this path is not one)");
    if (!fs::exists(st)) {
        fs::create_directories(path_, ec);
        if (ec) throw IoError("cannot create the directory '" + path_ + "' (--" + option + "): " + ec.message());
    }
    if (::access(path_.c_str(), W_OK | X_OK) != 0) fail("write into the directory", path_, errno);
}

std::string OutputDir::file(const std::string& name) const { return path_ + "/" + name; }

void OutputDir::note_existing(const std::string& name) {
    struct stat st;
    if (::stat(file(name).c_str(), &st) == 0) replaced_.push_back(name);
}

void OutputDir::write(const std::string& name, const std::string& content) {
    note_existing(name);
    write_file_atomic(file(name), content);
}

void OutputDir::commit(const std::string& from, const std::string& to) {
    note_existing(to);
    if (std::rename(file(from).c_str(), file(to).c_str()) != 0) fail("write", file(to), errno);
}

std::string OutputDir::replaced_note() const {
    if (replaced_.empty()) return {};
    std::string s = "replaced " + std::to_string(replaced_.size()) + " existing file" + (replaced_.size() > 1 ? "s" : "") +
                    " in " + path_ + ":";
    for (const auto& r : replaced_) s += " " + r;
    return s + "\n";
}

}  // namespace punchkit::app
