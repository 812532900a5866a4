#pragma once
// Development skulls with parts cut away, as forensic skulls come to the lab: the faces of a region removed,
// the region set by the whole skull's Rhine dowels (anatomical frame: +X left, +Y up, +Z anterior, as
// mean-skull-skin lies). "No mandible" is the accuracy benchmark's cut (tests/bench/accuracy_bench.cpp).

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "forensic/dowel.h"
#include "mesh/remove_unreferenced_vertices.h"
#include "mesh/triangle_mesh.h"

namespace likeness::testing {

enum class MissingPart {
    Mandible,           // below the occlusal-line dowels' height, in front of the supraglenoid points less 15 mm
    NasalBones,         // the bridge from nasion to end-of-nasals, 12 mm either side of the midline
    LeftZygomaticArch,  // the arch's lateral 10 mm from the arch root to 15 mm behind lateral-orbit-l
    Teeth,              // edentulous: the band between prosthion and infradentale in front of the rami
};

// Whether `p` lies in `part` of the skull whose whole-skull Rhine dowels are `whole`.
inline std::function<bool(const Vec3&)> missingRegion(const forensic::DowelSet& whole, MissingPart part) {
    const auto at = [&](const char* name) { return whole.find(name)->position; };
    switch (part) {
        case MissingPart::Mandible: {
            const double y = 0.5 * (at("occlusal-line-l").y() + at("occlusal-line-r").y());
            const double z = 0.5 * (at("supraglenoid-l").z() + at("supraglenoid-r").z()) - 15.0;
            return [=](const Vec3& p) { return p.y() < y && p.z() > z; };
        }
        case MissingPart::NasalBones: {
            const Vec3 top = at("nasion"), bottom = at("end-of-nasals");
            return [=](const Vec3& p) {
                return std::abs(p.x()) < 12.0 && p.y() < top.y() - 2.0 && p.y() > bottom.y() - 2.0 &&
                       p.z() > top.z() - 15.0;
            };
        }
        case MissingPart::LeftZygomaticArch: {
            const Vec3 arch = at("zygomatic-arch-l"), root = at("supraglenoid-l"), orbit = at("lateral-orbit-l");
            return [=](const Vec3& p) {
                return p.x() > arch.x() - 10.0 && std::abs(p.y() - arch.y()) < 12.0 && p.z() > root.z() &&
                       p.z() < orbit.z() - 15.0;
            };
        }
        case MissingPart::Teeth: {
            const double top = at("upper-lip-margin").y(), bottom = at("lower-lip-margin").y();
            const double z = 0.5 * (at("occlusal-line-l").z() + at("occlusal-line-r").z()) + 5.0;
            return [=](const Vec3& p) { return p.y() < top && p.y() > bottom && p.z() > z; };
        }
    }
    return [](const Vec3&) { return false; };
}

// `skull` without the faces whose centroid lies in `part`, and without the vertices they leave unused.
inline mesh::TriangleMesh withoutPart(mesh::TriangleMesh skull, const forensic::DowelSet& whole, MissingPart part) {
    const auto removed = missingRegion(whole, part);
    std::erase_if(skull.faces, [&](const Eigen::Vector3i& f) {
        return removed((skull.positions[f[0]] + skull.positions[f[1]] + skull.positions[f[2]]) / 3.0);
    });
    mesh::removeUnreferencedVertices(skull);
    return skull;
}

// The dowels of `whole` that stand outside `part` (a dowel on removed bone is dropped).
inline forensic::DowelSet dowelsOutside(const forensic::DowelSet& whole, MissingPart part) {
    const auto removed = missingRegion(whole, part);
    forensic::DowelSet kept = whole;
    std::erase_if(kept.dowels, [&](const forensic::Dowel& d) { return removed(d.position); });
    return kept;
}

}  // namespace likeness::testing
