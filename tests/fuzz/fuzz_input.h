#pragma once
// Shared by the libFuzzer targets of the path-taking readers: the input is written to a file in this
// process's own folder, /tmp/likeness-fuzz-<pid>/, so the reader runs through the same entry the CLI
// uses, its file-level checks (extension, size, detached data files, the DICOM folder) included.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "core/error.h"

namespace likeness::fuzz {

// /tmp/likeness-fuzz-<pid>, created on first use.
inline const std::filesystem::path& scratchFolder() {
    static const std::filesystem::path folder = [] {
        std::filesystem::path p =
            std::filesystem::temp_directory_path() / ("likeness-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(p);
        return p;
    }();
    return folder;
}

// Writes `bytes` to scratchFolder()/name and returns the path.
inline std::string writeScratch(const std::string& name, std::string_view bytes) {
    const std::filesystem::path path = scratchFolder() / name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) std::abort();  // the fuzzing machine, not the reader, failed
    return path.string();
}

inline std::string_view asBytes(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// For detached headers: the input is "<header>\n--data--\n<data>"; the header is written to `name`,
// the data (empty without the separator) to "volume.raw" beside it, which the seeds' headers name.
inline std::string writeDetached(const std::string& name, const std::uint8_t* data, std::size_t size) {
    static constexpr std::string_view separator = "\n--data--\n";
    const std::string_view all = asBytes(data, size);
    const std::size_t at = all.find(separator);
    const std::string_view header = at == std::string_view::npos ? all : all.substr(0, at + 1);
    const std::string_view rest =
        at == std::string_view::npos ? std::string_view{} : all.substr(at + separator.size());
    writeScratch("volume.raw", rest);
    return writeScratch(name, header);
}

// Runs `read` on the input written as `name`: a result or likeness::Error is fine; anything else
// escapes and libFuzzer reports it.
template <typename Read>
int readFile(const std::string& name, const std::uint8_t* data, std::size_t size, Read read) {
    const std::string path = writeScratch(name, asBytes(data, size));
    try {
        read(path);
    } catch (const likeness::Error&) {
    }
    return 0;
}

}  // namespace likeness::fuzz
