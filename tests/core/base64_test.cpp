// Base64: the RFC 4648 test vectors, round trips of every length 0-40, and malformed input refused.
#include <random>
#include <string>

#include <catch2/catch.hpp>

#include "core/base64.h"

using namespace likeness;

TEST_CASE("base64Encode matches the RFC 4648 test vectors", "[base64]") {
    const std::pair<std::string, std::string> vectors[] = {{"", ""},
                                                           {"f", "Zg=="},
                                                           {"fo", "Zm8="},
                                                           {"foo", "Zm9v"},
                                                           {"foob", "Zm9vYg=="},
                                                           {"fooba", "Zm9vYmE="},
                                                           {"foobar", "Zm9vYmFy"}};
    for (const auto& [plain, encoded] : vectors) {
        CHECK(base64Encode(plain.data(), plain.size()) == encoded);
        const auto decoded = base64Decode(encoded);
        REQUIRE(decoded);
        CHECK(std::string(decoded->begin(), decoded->end()) == plain);
    }
}

TEST_CASE("base64 round-trips random bytes of every length", "[base64]") {
    std::mt19937 rng(5);
    for (std::size_t n = 0; n <= 40; ++n) {
        std::vector<std::uint8_t> bytes(n);
        for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
        const auto decoded = base64Decode(base64Encode(bytes.data(), bytes.size()));
        REQUIRE(decoded);
        CHECK(*decoded == bytes);
    }
}

TEST_CASE("base64Decode refuses malformed text", "[base64]") {
    CHECK_FALSE(base64Decode("Zm9"));       // length not a multiple of 4
    CHECK_FALSE(base64Decode("Zm9v!A=="));  // character outside the alphabet
    CHECK_FALSE(base64Decode("Zg==Zm9v"));  // padding before the end
    CHECK_FALSE(base64Decode("Z==="));      // three padding characters
}
