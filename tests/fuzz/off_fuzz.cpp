// libFuzzer target for readOff: any input must either give a mesh that validates or throw
// likeness::Error; anything else (a crash, a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "core/error.h"
#include "mesh/off_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    try {
        const likeness::mesh::TriangleMesh mesh = likeness::mesh::readOff(in, "fuzz.off");
        mesh.validate("fuzz.off");
    } catch (const likeness::Error&) {
    }
    return 0;
}
