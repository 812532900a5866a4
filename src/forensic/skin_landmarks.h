#pragma once
// Skin landmarks of a head mesh: the skin-surface points over the catalogues' craniofacial landmarks
// (Rhine's 32 always, Manhein's and Helmer's where placed), in the mesh's own frame and units, with the
// transform that takes them (and the mesh) to the template frame.
//
// File "format": "likeness-skin-landmarks/1":
//   {"format", "mesh": "<file name>", "units": "source" | "mm",
//    "transform": {"scale": s, "rotation": [[r00,r01,r02],[..],[..]], "translation": [x,y,z]}?,
//    "landmarks": [{"name": "glabella", "position": [x,y,z]}, ...]}
// x_template = scale * rotation * x_mesh + translation (mm; +Y up, +Z anterior, +X the subject's left,
// origin between the ears). A missing transform is the identity (a mesh already in mm, in the frame).

#include <string>
#include <vector>

#include "core/json_file.h"
#include "core/types.h"

namespace likeness::forensic {

inline constexpr const char* kSkinLandmarksFormat = "likeness-skin-landmarks/1";

// A similarity x -> scale * R x + t from a mesh's frame to the template frame.
struct HeadTransform {
    double scale = 1.0;
    Mat3 rotation = Mat3::Identity();
    Vec3 translation = Vec3::Zero();

    Vec3 apply(const Vec3& x) const { return scale * (rotation * x) + translation; }
};
Json headTransformToJson(const HeadTransform& t);
// Throws Error naming `context` for a non-positive scale or a rotation that is not orthonormal with
// determinant +1 (to 1e-6).
HeadTransform headTransformFromJson(const Json& value, const std::string& context);

struct SkinLandmark {
    std::string name;
    Vec3 position = Vec3::Zero();  // mesh frame and units
};

struct SkinLandmarks {
    std::string mesh;         // the mesh they were placed on (file name, informative)
    HeadTransform transform;  // mesh frame -> template frame
    std::vector<SkinLandmark> landmarks;
};

// The catalogues whose landmarks a template may carry, in this order (assets/landmarks/<name>.json).
inline constexpr const char* kSkinLandmarkCatalogues[] = {"rhine", "manhein", "helmer"};

// One of those catalogues' names (every entry, bilateral ones as <point>-l / <point>-r), in file order.
struct SkinLandmarkCatalogue {
    std::string catalogue;  // "rhine", "manhein", "helmer"
    std::vector<std::string> names;
};
// The three catalogues, read once from forensic::assetsDirectory(); throws Error when they cannot be read.
const std::vector<SkinLandmarkCatalogue>& skinLandmarkCatalogues();

// Every name a skin landmark file or a template may carry: the union of the three catalogues (95 names),
// in catalogue order (Rhine's 32, then Manhein's new names, then Helmer's new names, each in file order).
const std::vector<std::string>& skinLandmarkCatalogue();
// The names every file must carry: Rhine's 32 (10 midline, 11 bilateral), in table order. The others
// are optional.
const std::vector<std::string>& requiredSkinLandmarks();
// The catalogues of which every name is in `names`, in catalogue order (always "rhine" first for a
// checked file).
std::vector<std::string> coveredCatalogues(const std::vector<std::string>& names);

// Reads and checks a landmark file: format, fields, every name from skinLandmarkCatalogue() at most once,
// every required (Rhine) name present. The landmarks come back in catalogue order.
SkinLandmarks readSkinLandmarks(const std::string& path);
SkinLandmarks skinLandmarksFromJson(const Json& doc, const std::string& context);
Json skinLandmarksToJson(const SkinLandmarks& landmarks);

}  // namespace likeness::forensic
