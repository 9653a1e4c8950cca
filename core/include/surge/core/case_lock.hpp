// CASEDIR/out/.lock: one surge process at a time writes into a case folder (`surge run`,
// and the tools that write into it: `surge gencase` over it, `surge post vtk` into it).
// The lock is an flock(2) on the file, held while the process lives, so a process that
// dies (kill -9, power loss) releases it by itself; the file names its holder (pid, host,
// command, start time) for the message a second process gets. A lock file left behind by
// a dead process is stale: the next process takes it over and says so.
#pragma once

#include <filesystem>
#include <string>

namespace surge {

class CaseLock {
public:
    // Takes the lock of casedir for `command` (e.g. "surge run"), creating CASEDIR/out when
    // needed. BusyError naming the holder when another live process holds it.
    CaseLock(const std::filesystem::path& casedir, const std::string& command);
    ~CaseLock();   // removes the lock file and releases it
    CaseLock(const CaseLock&) = delete;
    CaseLock& operator=(const CaseLock&) = delete;

    // What a stale lock file said (its holder is gone), empty when there was none.
    const std::string& stale() const { return stale_; }
    const std::filesystem::path& file() const { return file_; }
    static std::filesystem::path file_of(const std::filesystem::path& casedir);
    // True when path is casedir or lies under it (after resolving . and .. and links).
    static bool inside(const std::filesystem::path& casedir, const std::filesystem::path& path);

private:
    std::filesystem::path file_;
    int fd_ = -1;
    bool made_folder_ = false;   // CASEDIR/out did not exist: removed again if left empty
    std::string stale_;
};

}  // namespace surge
