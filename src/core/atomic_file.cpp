#include "core/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

#include "core/error.h"
#include "core/temporary_file.h"

namespace likeness {
namespace {

void syncFile(const std::string& path) {
    int fd = ::open(path.c_str(), O_RDONLY);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
}

}  // namespace

void writeFileAtomic(const std::string& path, const std::function<void(std::ostream&)>& write) {
    removeStaleTemporaries(path);
    TemporaryFile tmp(path);
    {
        std::ofstream out(tmp.path(), std::ios::binary | std::ios::trunc);
        if (!out) throwFileError(path, std::string("cannot create a temporary file for saving: ") + std::strerror(errno));
        write(out);
        out.flush();
        if (!out) throwFileError(path, "writing failed (disk full or not writable); the previous file is unchanged");
    }
    syncFile(tmp.path());
    std::error_code ec;
    std::filesystem::rename(tmp.path(), path, ec);
    if (ec) throwFileError(path, "cannot replace the file: " + ec.message() + "; the previous file is unchanged");
    tmp.release();
}

void writeFileAtomic(const std::string& path, const std::string& bytes) {
    writeFileAtomic(path, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throwFileError(path, std::string("cannot open for reading: ") + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throwFileError(path, "read error");
    return ss.str();
}

}  // namespace likeness
