#include "reconstruction/missing_landmarks.h"

#include <filesystem>

#include "forensic/assets_directory.h"
#include "forensic/landmark_catalogue.h"

namespace likeness::reconstruction {

std::vector<std::string> missingLandmarks(const forensic::DowelSet& dowels) {
    if (dowels.landmarkSet.empty()) return {};
    const std::string assets = forensic::assetsDirectory();
    if (!std::filesystem::exists(assets + "/landmarks/" + dowels.landmarkSet + ".json")) return {};
    const forensic::LandmarkCatalogue catalogue = forensic::loadLandmarkCatalogue(assets, dowels.landmarkSet);
    std::vector<std::string> missing;
    for (const forensic::Landmark& l : catalogue.landmarks())
        if (!dowels.find(l.name)) missing.push_back(l.name);
    return missing;
}

std::string missingLandmarksSummary(const std::vector<std::string>& missing, const forensic::DowelSet& dowels,
                                    const std::string& method) {
    if (missing.empty()) return {};
    std::string names;
    for (const std::string& n : missing) names += (names.empty() ? "" : ", ") + n;
    const std::string there = method == "hspline"         ? "the template and its prior shape the face there"
                              : method == "template-free" ? "the network triangles at them are left out"
                                                          : "the face there comes from the dowels around";
    return "  no dowel for " + std::to_string(missing.size()) + " of " + dowels.landmarkSet + "'s landmarks (" + there +
           "): " + names;
}

}  // namespace likeness::reconstruction
