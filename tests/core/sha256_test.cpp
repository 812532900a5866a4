// SHA-256 against the FIPS 180-2 test vectors.
#include <catch2/catch.hpp>

#include "core/sha256.h"

TEST_CASE("sha256Hex matches the published test vectors", "[sha256]") {
    CHECK(likeness::sha256Hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    CHECK(likeness::sha256Hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    CHECK(likeness::sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
          "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}
