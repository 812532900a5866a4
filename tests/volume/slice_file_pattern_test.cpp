#include <catch2/catch.hpp>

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
