#include "volume/dicom_file_check.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <string_view>

namespace likeness::volume::detail {
namespace {

// The VRs of PS3.5 6.2, and those with a 4-byte length after two reserved bytes (PS3.5 7.1.2).
constexpr std::string_view kVrs = "AE AS AT CS DA DS DT FD FL IS LO LT OB OD OF OL OV OW PN SH SL SQ SS ST SV TM "
                                  "UC UI UL UN UR US UT UV";
constexpr std::string_view kLongVrs = "OB OD OF OL OV OW SQ SV UC UN UR UT UV";

bool listed(std::string_view list, std::string_view vr) {
    const auto at = list.find(vr);
    return vr.size() == 2 && at != std::string_view::npos && at % 3 == 0;
}

std::uint32_t u16(const unsigned char* b) { return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8; }
std::uint32_t u32(const unsigned char* b) { return u16(b) | u16(b + 2) << 16; }

// One element's tag, VR (explicit only) and length, and the bytes before its value.
struct ElementHead {
    std::uint32_t group = 0, element = 0;
    std::string vr;
    std::uint64_t length = 0, header = 8;
};

class Walk {
public:
    explicit Walk(const std::string& file) : in_(file, std::ios::binary) {
        in_.seekg(0, std::ios::end);
        size_ = in_.good() ? static_cast<std::uint64_t>(in_.tellg()) : 0;
    }
    std::uint64_t size() const { return size_; }

    // The element at `at` (false when fewer than 8 bytes are left; a long explicit VR cut short
    // reads as length 0xffffffff, which the caller refuses).
    bool head(std::uint64_t at, bool explicitVr, ElementHead& e) {
        unsigned char b[12];
        if (!read(at, b, 8)) return false;
        e.group = u16(b);
        e.element = u16(b + 2);
        explicitVr = explicitVr && e.group != 0xfffe;  // items and delimiters have no VR
        e.vr = explicitVr ? std::string{char(b[4]), char(b[5])} : std::string();
        e.length = explicitVr ? u16(b + 6) : u32(b + 4);
        e.header = 8;
        if (explicitVr && listed(kLongVrs, e.vr)) {
            e.length = read(at + 8, b + 8, 4) ? u32(b + 8) : 0xffffffffu;
            e.header = 12;
        }
        return true;
    }

    bool read(std::uint64_t at, unsigned char* out, std::size_t n) {
        in_.clear();
        in_.seekg(static_cast<std::streamoff>(at));
        return static_cast<bool>(in_.read(reinterpret_cast<char*>(out), static_cast<std::streamsize>(n)));
    }

    std::uint32_t u32At(std::uint64_t at) {
        unsigned char b[4] = {0, 0, 0, 0};
        read(at, b, 4);
        return u32(b);
    }

    std::string text(std::uint64_t at, std::uint64_t n) {
        std::string s(n, '\0');
        read(at, reinterpret_cast<unsigned char*>(s.data()), n);
        while (!s.empty() && (s.back() == '\0' || s.back() == ' ')) s.pop_back();
        return s;
    }

private:
    std::ifstream in_;
    std::uint64_t size_ = 0;
};

std::string where(const char* what, std::uint64_t at) { return std::string(what) + " at byte " + std::to_string(at); }

// The file meta group from `at`; leaves `at` at the data set and `syntax` holding the Transfer Syntax UID.
std::string brokenMeta(Walk& walk, std::uint64_t& at, std::string& syntax) {
    // The meta elements' VRs are fixed by the standard (PS3.10 7.1); GDCM asserts on others.
    static const std::map<std::uint32_t, std::string> kMetaVr = {
        {0x0000, "UL"}, {0x0001, "OB"}, {0x0002, "UI"}, {0x0003, "UI"}, {0x0010, "UI"}, {0x0012, "UI"},
        {0x0013, "SH"}, {0x0016, "AE"}, {0x0017, "AE"}, {0x0018, "AE"}, {0x0100, "UI"}, {0x0102, "OB"}};
    ElementHead e;
    std::optional<std::uint64_t> groupEnd;  // from (0002,0000), the group length
    while (walk.head(at, true, e) && e.group == 0x0002) {
        if (!listed(kVrs, e.vr)) return where("file meta element", at) + " has no known explicit VR";
        if (const auto it = kMetaVr.find(e.element); it != kMetaVr.end() && it->second != e.vr)
            return where("file meta element", at) + " has VR " + e.vr + ", not " + it->second;
        if (e.length == 0xffffffffu || at + e.header + e.length > walk.size())
            return where("file meta element", at) + " runs past the end of the file";
        if (e.element == 0x0010 && e.length < 256) syntax = walk.text(at + e.header, e.length);
        if (e.element == 0x0000 && e.length == 4) groupEnd = at + e.header + walk.u32At(at + e.header);
        at += e.header + e.length;
    }
    // GDCM reads the group as far as its group length says and asserts when that is past the end of the
    // file (a group length off by a few bytes inside the file is common, and GDCM copes with it).
    if (at + 8 > walk.size()) return "the file ends in its file meta information (no data set follows)";
    if (groupEnd && *groupEnd + 8 > walk.size())
        return "the file meta group length says it ends at byte " + std::to_string(*groupEnd) +
               ", past the end of the file (" + std::to_string(walk.size()) + " bytes)";
    return {};
}

// The data set's elements from `at` to the end of the file, sequences and items included (walked into,
// not over), but for the pixel data's length, which the reader checks itself. GDCM allocates a value of
// the declared length before reading it, anywhere in the file.
std::string brokenDataSet(Walk& walk, std::uint64_t at, bool explicitVr) {
    ElementHead e;
    while (walk.head(at, explicitVr, e)) {
        const bool pixels = e.group == 0x7fe0 && e.element == 0x0010;
        if (pixels && e.length == 0xffffffffu) return {};  // encapsulated fragments: GDCM checks each
        if (e.vr == "UN" && e.length == 0xffffffffu) return {};  // a sequence in implicit VR inside: not walked
        const bool into = e.group == 0xfffe || e.length == 0xffffffffu || e.vr == "SQ";
        if (e.group != 0xfffe && e.length != 0xffffffffu && at + e.header + e.length > walk.size()) {
            if (pixels) return {};  // the reader names the missing bytes
            char tag[16];
            std::snprintf(tag, sizeof tag, "(%04x,%04x)", unsigned(e.group), unsigned(e.element));
            return "data element " + std::string(tag) + " at byte " + std::to_string(at) + " declares " +
                   std::to_string(e.length) + " bytes, past the end of the file";
        }
        at += e.header + (into ? 0 : e.length);
    }
    return {};
}

}  // namespace

std::string brokenDicomFile(const std::string& file) {
    Walk walk(file);
    unsigned char start[132];
    if (!(walk.read(0, start, 132) && std::string_view(reinterpret_cast<char*>(start) + 128, 4) == "DICM"))
        return std::string(kNotPart10);  // GDCM guesses the encoding of such files and aborts on some
    ElementHead first;
    if (!(walk.head(132, true, first) && first.group == 0x0002))
        return "no file meta information (group 0002) after the DICM preamble";  // GDCM guesses on such files
    std::uint64_t at = 132;
    std::string syntax;
    if (std::string why = brokenMeta(walk, at, syntax); !why.empty()) return why;
    if (syntax == "1.2.840.10008.1.2.2" || syntax == "1.2.840.10008.1.2.1.99") return {};
    return brokenDataSet(walk, at, syntax != "1.2.840.10008.1.2");
}

}  // namespace likeness::volume::detail
