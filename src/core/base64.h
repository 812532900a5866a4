#pragma once
// Base64 (RFC 4648, standard alphabet, '=' padding) for binary arrays stored inside JSON files.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace likeness {

// Encodes `size` bytes at `data`; 4 characters per 3 bytes.
std::string base64Encode(const void* data, std::size_t size);

// Decodes `text` (no white space). Returns nothing for a length that is not a multiple of 4, a character
// outside the alphabet, or padding anywhere but at the end.
std::optional<std::vector<std::uint8_t>> base64Decode(std::string_view text);

}  // namespace likeness
