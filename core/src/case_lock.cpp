#include "surge/core/case_lock.hpp"

#include "surge/core/clock.hpp"
#include "surge/core/errors.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace surge {
namespace fs = std::filesystem;

namespace {
std::string read_all(int fd) {
    std::string s;
    char buf[512];
    ::lseek(fd, 0, SEEK_SET);
    ssize_t n = 0;
    while ((n = ::read(fd, buf, sizeof buf)) > 0 && s.size() < 4096) s.append(buf, static_cast<std::size_t>(n));
    return s;
}

// "pid 12 on host h (surge run, since 2026-...)" from the file's lines.
std::string describe(const std::string& text) {
    auto field = [&](const std::string& key) {
        const auto p = text.find(key + " ");
        if (p == std::string::npos) return std::string("?");
        const auto e = text.find('\n', p);
        return shown(text.substr(p + key.size() + 1, e == std::string::npos ? std::string::npos : e - p - key.size() - 1), 60);
    };
    return field("command") + " (pid " + field("pid") + " on host " + field("host") + ", since " +
           field("since") + ")";
}

std::string host_name() {
    char h[256] = {0};
    if (::gethostname(h, sizeof h - 1) != 0) return "?";
    return h;
}
}  // namespace

fs::path CaseLock::file_of(const fs::path& casedir) { return casedir / "out" / ".lock"; }

bool CaseLock::inside(const fs::path& casedir, const fs::path& path) {
    std::error_code ec;
    const fs::path c = fs::weakly_canonical(fs::absolute(casedir), ec), p = fs::weakly_canonical(fs::absolute(path), ec);
    const fs::path rel = p.lexically_relative(c);
    return !rel.empty() && *rel.begin() != "..";
}

CaseLock::CaseLock(const fs::path& casedir, const std::string& command) : file_(file_of(casedir)) {
    std::error_code ec;
    made_folder_ = !fs::exists(file_.parent_path());
    fs::create_directories(file_.parent_path(), ec);
    if (ec) throw OutputError(file_.parent_path().string() + ": cannot create folder: " + ec.message(), ec.value());
    // A holder removes the file as it lets go; whoever opened the old file meanwhile finds
    // it no longer at the path and tries again.
    for (int attempt = 0; attempt < 20; ++attempt) {
        const int fd = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd < 0) {
            const int err = errno;
            throw OutputError(file_.string() + ": cannot create the lock: " + std::strerror(err), err);
        }
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
            const int err = errno;
            const std::string holder = read_all(fd);
            ::close(fd);
            if (made_folder_) ::rmdir(file_.parent_path().c_str());
            if (err == EWOULDBLOCK)
                throw BusyError(casedir.string() + " is in use by " + describe(holder) + ": " +
                                file_.string() + " is held; wait until it ends or stop it first");
            throw OutputError(file_.string() + ": cannot lock: " + std::strerror(err), err);
        }
        struct stat held {}, now {};
        if (::fstat(fd, &held) != 0 || ::stat(file_.c_str(), &now) != 0 || held.st_ino != now.st_ino ||
            held.st_dev != now.st_dev) {
            ::close(fd);
            continue;
        }
        const std::string old = read_all(fd);
        if (!old.empty()) stale_ = "stale lock " + file_.string() + " of " + describe(old) +
                                   ", which no longer runs: taken over";
        const std::string me = "pid " + std::to_string(::getpid()) + "\nhost " + host_name() +
                               "\ncommand " + command + "\nsince " + utc_now() + "\n";
        if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
            const int err = errno;
            ::unlink(file_.c_str());
            ::close(fd);
            throw OutputError(file_.string() + ": cannot write the lock: " + std::strerror(err), err);
        }
        fd_ = fd;
        return;
    }
    throw BusyError(file_.string() + ": could not take the lock (it keeps changing hands)");
}

CaseLock::~CaseLock() {
    if (fd_ < 0) return;
    ::unlink(file_.c_str());   // while still held: nobody takes a file on its way out
    ::close(fd_);
    if (made_folder_) ::rmdir(file_.parent_path().c_str());   // only if nothing was written
}

}  // namespace surge
