#include "project/project_case.h"

#include <set>

#include "core/error.h"
#include "evaluation/face_region.h"
#include "forensic/assets_directory.h"
#include "forensic/dowel_file.h"
#include "forensic/dowel_placement.h"
#include "forensic/skull_model.h"
#include "forensic/tissue_depth_library.h"
#include "mesh/mesh_reader.h"
#include "methods/template_head.h"
#include "project/project_file.h"
#include "reconstruction/load_case.h"
#include "reconstruction/template_library.h"

namespace likeness::project {

methods::ReconstructionOptions hsplineOptions(const PlanSpec& plan, int levels,
                                              const std::vector<forensic::Dowel>& dowels) {
    // Data sets by name: the standard dowels 0, the generated extra dowels 1, the vault dowels 2, every other
    // set in order.
    std::map<std::string, int> ids{{"standard", 0}, {"extra", 1}, {"vault", 2}};
    auto idOf = [&](const std::string& name) {
        const auto found = ids.find(name);
        if (found != ids.end()) return found->second;
        const int id = static_cast<int>(ids.size());
        ids[name] = id;
        return id;
    };
    std::set<std::string> names;
    for (const forensic::Dowel& d : dowels) names.insert(d.set);
    for (const auto& [name, setLevels] : plan.dataSetLevels) names.insert(name);
    for (const std::string& name : names) idOf(name);

    methods::ReconstructionOptions options;
    options.extraDowels = plan.extraDowels;
    options.fit.fitTangents = plan.tangents;
    options.dataSetIds = ids;
    options.plan = methods::defaultPlan(levels);
    if (!plan.steps.empty()) options.plan.steps = plan.steps;
    for (const auto& [name, setLevels] : plan.dataSetLevels) options.plan.dataSetLevels[idOf(name)] = setLevels;
    return options;
}

reconstruction::CaseInputs caseInputs(const Project& p, const std::string& path) {
    if (!p.skull) throw Error((path.empty() ? std::string("project") : path) + ": no skull loaded (step 1, Skull)");
    reconstruction::CaseInputs in;
    in.skull = p.skull->mesh.path;
    in.skullScale = p.skull->mesh.scale;
    in.dowelSet = forensic::DowelSet{p.landmarkSet, p.dowels};
    in.projectPath = path;
    in.variants = p.variants.variants;
    in.fill = p.variants.fill;
    in.tableFiles = p.variants.tableFiles;
    in.method = p.plan.method;
    in.templateHead = p.templateHead;
    in.prior = p.plan.prior;
    in.modeCount = p.plan.modeCount;
    in.cylinderOutlines = p.plan.cylinderOutlines;
    return in;
}

reconstruction::Case loadProjectCase(const Project& p, const std::string& path) {
    reconstruction::Case c = reconstruction::loadCase(caseInputs(p, path));
    if (c.templateHead) c.hspline = hsplineOptions(p.plan, c.templateHead->surface.levelCount(), c.dowels.dowels);
    return c;
}

std::optional<SkullOrientation> orientationFromDowels(const std::vector<forensic::Dowel>& dowels) {
    std::vector<evaluation::FaceLandmark> landmarks;
    for (const forensic::Dowel& d : dowels)
        if (!d.name.empty()) landmarks.push_back({d.name, d.position});
    try {
        const evaluation::FaceRegion region(landmarks);
        return SkullOrientation{region.anterior(), region.up()};
    } catch (const Error&) {
        return std::nullopt;
    }
}

CaseFiles sampleCase(const std::string& sampleDir) {
    const reconstruction::CaseInputs sample = reconstruction::sampleCaseInputs(sampleDir);
    CaseFiles c;
    c.skull = sample.skull;
    c.templateHead = sample.templateHead;
    c.dowels = sample.dowels;
    return c;
}

Project projectFromCase(const CaseFiles& files) {
    Project p;
    p.skull = SkullSource{MeshSource{absolutePath(files.skull), files.skullScale}, std::nullopt};
    p.templateHead = reconstruction::isTemplateName(files.templateHead) ? files.templateHead : absolutePath(files.templateHead);
    forensic::DowelSet dowels = forensic::readDowelFile(files.dowels);
    if (!dowels.landmarkSet.empty()) p.landmarkSet = dowels.landmarkSet;

    const std::string ownGroup = files.table.substr(files.table.rfind(':') + 1);
    p.variants.variants = reconstruction::variantChoices(files.table, files.groups);
    for (std::size_t k = 0; k < files.groups.size(); ++k)
        if (files.groups[k] == ownGroup) p.variants.active = p.variants.variants[k].name;
    if (p.variants.active.empty() && !p.variants.variants.empty()) p.variants.active = p.variants.variants[0].name;
    p.steps.current = 3;
    p.steps.complete = {1, 2};

    methods::readTemplate(reconstruction::resolveTemplate(p.templateHead));  // unreadable files fail here, with their names
    const forensic::TissueDepthLibrary library = reconstruction::depthLibrary(p.variants.tableFiles);
    for (const VariantChoice& v : p.variants.variants) library.resolve(v.table);
    // The bases as placed on the skull; directions and depths stay as the file gives them.
    mesh::ReadOptions readOptions;
    readOptions.scale = files.skullScale;
    readOptions.expectSkull = true;
    const forensic::SkullModel skull(mesh::readMesh(p.skull->mesh.path, readOptions));
    forensic::DowelSet placed{p.landmarkSet, dowels.dowels};
    forensic::PlacementOptions placement;
    placement.context = "project";
    forensic::placeDowels(skull, placed, placement);
    p.dowels = dowels.dowels;
    for (std::size_t i = 0; i < p.dowels.size(); ++i) p.dowels[i].position = placed.dowels[i].position;
    p.orientation = orientationFromDowels(p.dowels);
    return p;
}

}  // namespace likeness::project
