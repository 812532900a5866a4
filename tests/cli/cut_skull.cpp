// likeness_test_cut_skull SKULL WHOLE_DOWELS PART OUT: writes SKULL without PART (mandible, nasal-bones,
// left-zygomatic-arch, teeth; tests/incomplete_skull.h), the region set by the whole skull's Rhine dowels.
#include <cstdio>
#include <map>
#include <string>

#include "core/error.h"
#include "forensic/dowel_file.h"
#include "incomplete_skull.h"
#include "mesh/mesh_reader.h"
#include "mesh/mesh_writer.h"

int main(int argc, char** argv) {
    using likeness::testing::MissingPart;
    const std::map<std::string, MissingPart> parts{{"mandible", MissingPart::Mandible},
                                                   {"nasal-bones", MissingPart::NasalBones},
                                                   {"left-zygomatic-arch", MissingPart::LeftZygomaticArch},
                                                   {"teeth", MissingPart::Teeth}};
    if (argc != 5 || !parts.count(argv[3])) {
        std::fprintf(stderr, "usage: %s SKULL WHOLE_DOWELS mandible|nasal-bones|left-zygomatic-arch|teeth OUT\n",
                     argv[0]);
        return 2;
    }
    try {
        const likeness::forensic::DowelSet whole = likeness::forensic::readDowelFile(argv[2]);
        likeness::mesh::writeMesh(
            argv[4], likeness::testing::withoutPart(likeness::mesh::readMesh(argv[1]), whole, parts.at(argv[3])));
    } catch (const likeness::Error& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return 0;
}
