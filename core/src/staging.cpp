#include "surge/core/staging.hpp"

#include "surge/core/errors.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>
#include <system_error>

namespace surge {
namespace fs = std::filesystem;

namespace {
std::string random_suffix() {
    std::random_device rd;
    return std::to_string(rd() % 1000000u);
}

[[noreturn]] void fail_io(const fs::path& path, const std::string& what, int err) {
    throw OutputError(path.string() + ": " + what + ": " + std::strerror(err), err);
}

// write(2) until everything is out (short writes, EINTR); returns 0 or the errno.
int write_all(int fd, const char* p, std::size_t n) {
    while (n > 0) {
        const ssize_t w = ::write(fd, p, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        if (w == 0) return EIO;
        p += w;
        n -= static_cast<std::size_t>(w);
    }
    return 0;
}

// The folder's entry for a renamed file is durable only after the folder itself is synced.
void sync_folder(const fs::path& dir) {
    const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;   // best effort: some file systems refuse to open folders
    ::fsync(fd);
    ::close(fd);
}
}  // namespace

StagingDir::StagingDir(const fs::path& target) : target_(fs::absolute(target)) {
    fs::path parent = target_.parent_path();
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec) throw OutputError(parent.string() + ": cannot create folder: " + ec.message(), ec.value());
    tmp_ = parent / ("." + target_.filename().string() + ".tmp-" + random_suffix());
    fs::create_directory(tmp_, ec);
    if (ec) throw OutputError(tmp_.string() + ": cannot create folder: " + ec.message(), ec.value());
}

StagingDir::~StagingDir() {
    if (!committed_) {
        std::error_code ec;
        fs::remove_all(tmp_, ec);
    }
}

void StagingDir::commit() {
    std::error_code ec;
    fs::path old;
    if (fs::exists(target_)) {
        old = target_.parent_path() / ("." + target_.filename().string() + ".old-" + random_suffix());
        fs::rename(target_, old, ec);
        if (ec) throw OutputError(target_.string() + ": cannot replace existing folder: " + ec.message(), ec.value());
    }
    fs::rename(tmp_, target_, ec);
    if (ec) {
        if (!old.empty()) fs::rename(old, target_);
        throw OutputError(target_.string() + ": cannot move output into place: " + ec.message(), ec.value());
    }
    committed_ = true;
    sync_folder(target_.parent_path());
    if (!old.empty()) fs::remove_all(old, ec);
}

void write_file_atomic(const fs::path& path, const void* data, std::size_t size) {
    fs::path tmp = path;
    tmp += ".tmp";
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) fail_io(path, "cannot write", errno);
    int err = write_all(fd, static_cast<const char*>(data), size);
    if (!err && ::fsync(fd) != 0) err = errno;
    if (::close(fd) != 0 && !err) err = errno;
    if (!err && ::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
    if (err) {
        ::unlink(tmp.c_str());
        fail_io(path, "cannot write", err);
    }
    sync_folder(path.parent_path());
}

AppendFile::AppendFile(const fs::path& path, long long keep_bytes) : path_(path) {
    if (keep_bytes >= 0) {
        struct stat st {};
        if (::stat(path.c_str(), &st) != 0)
            throw RunError(path.string() + ": missing (the checkpoint expects it to exist)");
        if (static_cast<long long>(st.st_size) < keep_bytes)
            throw RunError(path.string() + ": shorter than the checkpoint recorded (" +
                           std::to_string(keep_bytes) + " bytes); it was changed after the run");
        fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
        if (fd_ < 0) fail_io(path, "cannot open for writing", errno);
        if (::ftruncate(fd_, keep_bytes) != 0) {
            const int err = errno;
            ::close(fd_);
            fd_ = -1;
            fail_io(path, "cannot cut back to the checkpoint", err);
        }
        bytes_ = keep_bytes;
    } else {
        fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
        if (fd_ < 0) fail_io(path, "cannot open for writing", errno);
        bytes_ = 0;
    }
}

AppendFile AppendFile::open_existing(const fs::path& path) {
    AppendFile f;
    f.path_ = path;
    f.fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (f.fd_ < 0) fail_io(path, "cannot open for writing", errno);
    struct stat st {};
    ::fstat(f.fd_, &st);
    f.bytes_ = static_cast<long long>(st.st_size);
    return f;
}

AppendFile::AppendFile(AppendFile&& o) noexcept : path_(std::move(o.path_)), fd_(o.fd_), bytes_(o.bytes_) {
    o.fd_ = -1;
}

AppendFile::~AppendFile() {
    if (fd_ >= 0) ::close(fd_);
}

void AppendFile::append(const std::string& text) {
    const int err = write_all(fd_, text.data(), text.size());
    if (err) {
        // Half a row must not stay: give the bytes back (shrinking needs no space).
        if (::ftruncate(fd_, bytes_) != 0) {}
        fail_io(path_, "cannot write", err);
    }
    bytes_ += static_cast<long long>(text.size());
}

void AppendFile::sync() {
    if (::fsync(fd_) != 0) fail_io(path_, "cannot write", errno);
}

}  // namespace surge
