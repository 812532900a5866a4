#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/text_lines.h"

using likeness::TextLines;

TEST_CASE("TextLines splits on newlines, drops carriage returns and reports offsets", "[core][text]") {
    const std::string text = "a b\r\n\nlast";
    TextLines lines(text);
    std::string_view line;
    std::vector<std::string> got;
    std::vector<std::size_t> offsets;
    while (lines.next(line)) {
        got.emplace_back(line);
        offsets.push_back(lines.offset());
    }
    CHECK(got == std::vector<std::string>{"a b", "", "last"});
    CHECK(offsets == std::vector<std::size_t>{5, 6, 10});
    CHECK(lines.lineNumber() == 3);

    TextLines tail(text, 6);  // from the third line on; a final '\n' gives no extra empty line
    CHECK(tail.next(line));
    CHECK(line == "last");
    CHECK_FALSE(tail.next(line));
    TextLines ending("x\n");
    CHECK(ending.next(line));
    CHECK_FALSE(ending.next(line));
    CHECK(ending.offset() == 2);
}
