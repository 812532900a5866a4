#include <catch2/catch.hpp>

#include <limits>

#include "core/error.h"
#include "volume/slice_file_pattern.h"

using namespace likeness::volume;
using Catch::Matchers::Contains;

TEST_CASE("slice file patterns expand like printf", "[volume][pattern]") {
    using V = std::vector<std::string>;
    CHECK(expandSliceFilePattern("CThead.%d", 1, 3, 1, "h") == V{"CThead.1", "CThead.2", "CThead.3"});
    CHECK(expandSliceFilePattern("s%03d.raw", 8, 12, 2, "h") == V{"s008.raw", "s010.raw", "s012.raw"});
    CHECK(expandSliceFilePattern("a%%%2d", 3, 1, -2, "h") == V{"a% 3", "a% 1"});
    CHECK_THROWS_WITH(expandSliceFilePattern("x%d%d", 1, 2, 1, "h.nhdr"), Contains("h.nhdr") && Contains("one %d"));
    CHECK_THROWS_WITH(expandSliceFilePattern("x%f", 1, 2, 1, "h"), Contains("%d"));
    CHECK_THROWS_WITH(expandSliceFilePattern("x%d", 1, 2, 0, "h"), Contains("range"));
    CHECK_THROWS_WITH(expandSliceFilePattern("x%d", 3, 2, 1, "h"), Contains("range"));
}

TEST_CASE("a slice number range is counted, and refused past the file limit, before any name is built",
          "[volume][pattern]") {
    using V = std::vector<std::string>;
    // 150000 names fit in memory: this range shows that the limit is checked at all.
    REQUIRE_THROWS_WITH(expandSliceFilePattern("s%d", 1, 150000, 1, "h.nhdr"),
                        Contains("h.nhdr") && Contains("150000 files, more than 100000"));
    CHECK_THROWS_WITH(expandSliceFilePattern("quarter.%d", 1, 2000000000, 1, "h"), Contains("2000000000 files"));
    const long long big = std::numeric_limits<long long>::max(), small = std::numeric_limits<long long>::min();
    CHECK_THROWS_WITH(expandSliceFilePattern("s%d", small, big, 1, "h"), Contains("more than 100000"));
    CHECK(expandSliceFilePattern("s%d", big - 1, big, 1, "h") ==
          V{"s" + std::to_string(big - 1), "s" + std::to_string(big)});
    CHECK(expandSliceFilePattern("s%d", small + 1, small, -1, "h") ==
          V{"s" + std::to_string(small + 1), "s" + std::to_string(small)});
    CHECK(expandSliceFilePattern("s%d", small, big, big, "h").size() == 3);
    CHECK(sliceFileCount(-5, 5, 5, "h") == 3);
    CHECK(sliceFileCount(5, -5, -3, "h") == 4);
}
