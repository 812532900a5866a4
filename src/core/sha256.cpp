#include "core/sha256.h"

#include <memory>

#include <openssl/evp.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace likeness {

std::string sha256Hex(const std::string& bytes) {
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int length = 0;
    if (!EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr))
        throw Error("SHA-256: the digest failed");
    static const char* hex = "0123456789abcdef";
    std::string out;
    for (unsigned int i = 0; i < length; ++i) {
        out += hex[digest[i] >> 4];
        out += hex[digest[i] & 15];
    }
    return out;
}

std::string sha256File(const std::string& path) {
    return sha256Hex(readFile(path));
}

}  // namespace likeness
