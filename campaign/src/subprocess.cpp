#include "surge/campaign/subprocess.hpp"

#include "surge/core/errors.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace surge::campaign {
namespace fs = std::filesystem;

fs::path self_exe() {
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw RunError("campaign: cannot read /proc/self/exe: " + ec.message());
    return p;
}

fs::path tool_exe() {
    const char* e = std::getenv("SURGE_EXE");
    return e && *e ? fs::path(e) : self_exe();
}

int exit_status(int st) {
    if (WIFEXITED(st)) return WEXITSTATUS(st);
    if (WIFSIGNALED(st)) return 128 + WTERMSIG(st);
    return 1;
}

namespace {
[[noreturn]] void exec_child(const fs::path& exe, const std::vector<std::string>& args) {
    std::vector<char*> argv;
    std::string arg0 = exe.string();
    argv.push_back(arg0.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(arg0.c_str(), argv.data());
    const std::string msg = "campaign: cannot run " + arg0 + ": " + std::strerror(errno) + "\n";
    (void)!write(2, msg.data(), msg.size());
    _exit(127);
}
}  // namespace

int run_and_wait(const fs::path& exe, const std::vector<std::string>& args) {
    std::cout.flush();
    std::cerr.flush();
    const pid_t pid = fork();
    if (pid < 0) throw RunError(std::string("campaign: fork failed: ") + std::strerror(errno));
    if (pid == 0) exec_child(exe, args);
    int st = 0;
    while (waitpid(pid, &st, 0) < 0)
        if (errno != EINTR) throw RunError(std::string("campaign: waitpid failed: ") + std::strerror(errno));
    return exit_status(st);
}

pid_t spawn_logged(const fs::path& exe, const std::vector<std::string>& args, const fs::path& log) {
    std::cout.flush();
    std::cerr.flush();
    const pid_t pid = fork();
    if (pid < 0) throw RunError(std::string("campaign: fork failed: ") + std::strerror(errno));
    if (pid == 0) {
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
        if (fd < 0) {
            const std::string msg = "campaign: cannot write " + log.string() + "\n";
            (void)!write(2, msg.data(), msg.size());
            _exit(127);
        }
        dup2(fd, 1);
        dup2(fd, 2);
        close(fd);
        const int devnull = open("/dev/null", O_RDONLY);
        if (devnull >= 0) {
            dup2(devnull, 0);
            close(devnull);
        }
        exec_child(exe, args);
    }
    return pid;
}

std::string shell_quote(const std::string& s) {
    if (!s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-./=:+,@%") == std::string::npos)
        return s;
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string command_line(const fs::path& exe, const std::vector<std::string>& args) {
    std::string s = shell_quote(exe.string());
    for (const std::string& a : args) s += " " + shell_quote(a);
    return s;
}

}  // namespace surge::campaign
