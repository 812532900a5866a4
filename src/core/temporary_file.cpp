#include "core/temporary_file.h"

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>

#include <signal.h>
#include <unistd.h>

namespace likeness {
namespace {

namespace fs = std::filesystem;

// The registered names, read by the signal handler: a slot holds a malloc'd C string or null. The
// handler only loads pointers and calls unlink(), both async-signal-safe.
constexpr int kSlots = 256;
std::array<std::atomic<char*>, kSlots> gSlots{};

void removeRegistered(int signal) {
    for (std::atomic<char*>& slot : gSlots)
        if (char* p = slot.load()) ::unlink(p);
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

// Installs the handler for SIGINT and SIGTERM where the signal has its default action (a program with its
// own handler keeps it).
void installHandlers() {
    for (int sig : {SIGINT, SIGTERM}) {
        struct sigaction old {};
        if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
        struct sigaction action {};
        action.sa_handler = removeRegistered;
        sigemptyset(&action.sa_mask);
        ::sigaction(sig, &action, nullptr);
    }
}

int registerName(const std::string& path) {
    installHandlers();
    char* copy = ::strdup(path.c_str());
    for (int i = 0; i < kSlots; ++i) {
        char* expected = nullptr;
        if (gSlots[i].compare_exchange_strong(expected, copy)) return i;
    }
    std::free(copy);  // more than kSlots at once: still removed on destruction, not on a signal
    return -1;
}

void unregisterName(int slot) {
    if (slot >= 0) std::free(gSlots[slot].exchange(nullptr));
}

bool processRunning(long pid) {
    return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

}  // namespace

std::string temporaryPathFor(const std::string& path) {
    static std::random_device rd;
    const fs::path p(path);
    const std::string name = p.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                             std::to_string(rd()) + p.extension().string();
    return (p.parent_path() / name).string();
}

int removeStaleTemporaries(const std::string& path) {
    const fs::path p(path);
    const std::string prefix = p.stem().string() + ".tmp-";
    const std::string extension = p.extension().string();
    const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
    int removed = 0;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (name.size() <= prefix.size() + extension.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
        if (name.compare(name.size() - extension.size(), extension.size(), extension) != 0) continue;
        char* end = nullptr;
        const long pid = std::strtol(name.c_str() + prefix.size(), &end, 10);
        if (end == name.c_str() + prefix.size() || *end != '-' || processRunning(pid)) continue;
        std::error_code removeError;
        if (fs::remove(e.path(), removeError)) ++removed;
    }
    return removed;
}

TemporaryFile::TemporaryFile(const std::string& target) : path_(temporaryPathFor(target)), slot_(registerName(path_)) {}

TemporaryFile::TemporaryFile(TemporaryFile&& other) noexcept : path_(std::move(other.path_)), slot_(other.slot_) {
    other.path_.clear();
    other.slot_ = -1;
}

TemporaryFile::~TemporaryFile() {
    if (!path_.empty()) ::unlink(path_.c_str());
    unregisterName(slot_);
}

void TemporaryFile::release() {
    unregisterName(slot_);
    slot_ = -1;
    path_.clear();
}

}  // namespace likeness
