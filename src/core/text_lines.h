#pragma once
// A line-by-line walk over text held in memory, shared by the text readers (OBJ, ASCII STL, NRRD and
// MetaImage headers): '\n' ends a line, a '\r' before it is dropped, nothing is copied.

#include <cstddef>
#include <string_view>

namespace likeness {

class TextLines {
  public:
    // Walks `text` from byte `start`. `text` must outlive the walk.
    explicit TextLines(std::string_view text, std::size_t start = 0) : text_(text), pos_(start) {}

    // The next line (without its end) into `line`; false once the text is used up.
    bool next(std::string_view& line) {
        if (pos_ >= text_.size()) return false;
        std::size_t end = text_.find('\n', pos_);
        const std::size_t after = end == std::string_view::npos ? text_.size() : end + 1;
        if (end == std::string_view::npos) end = text_.size();
        line = text_.substr(pos_, end - pos_);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        pos_ = after;
        ++number_;
        return true;
    }
    // 1-based number of the last line returned (counted from `start`).
    std::size_t lineNumber() const { return number_; }
    // The first byte after the last line returned and its '\n': where attached binary data begins.
    std::size_t offset() const { return pos_; }

  private:
    std::string_view text_;
    std::size_t pos_ = 0;
    std::size_t number_ = 0;
};

}  // namespace likeness
