#pragma once
// SHA-256 digests (OpenSSL's EVP interface), for recording exactly which inputs a report came from.

#include <string>

namespace likeness {

// Lower-case hex digest of `bytes`.
std::string sha256Hex(const std::string& bytes);
// Digest of the file at `path`; throws Error naming it when it cannot be read.
std::string sha256File(const std::string& path);

}  // namespace likeness
