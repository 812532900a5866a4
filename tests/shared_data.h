#pragma once
// The development data (../shared/data: real CT heads, skulls, skins) for the test cases tagged [shared].
// tests/CMakeLists.txt registers those cases only when the data is there, and names them as left out when it
// is not; inside them a missing file is a failure, never a skip.

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace likeness::testing {

// $LIKENESS_SHARED_DATA (set by CTest); FAILs the test case when it is unset or not a folder.
inline std::filesystem::path sharedDataRoot() {
    const char* root = std::getenv("LIKENESS_SHARED_DATA");
    if (!root || !std::filesystem::is_directory(root))
        FAIL("LIKENESS_SHARED_DATA does not name the development data folder (../shared/data)");
    return std::filesystem::path(root);
}

// The development data's file `relative` (for example "mean-skull-skin/skull.obj"); FAILs when it is missing.
inline std::string sharedDataFile(const std::string& relative) {
    const std::filesystem::path path = sharedDataRoot() / relative;
    if (!std::filesystem::exists(path)) FAIL(path.string() + ": missing from the development data");
    return path.string();
}

}  // namespace likeness::testing
