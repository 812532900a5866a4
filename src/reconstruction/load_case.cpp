#include "reconstruction/load_case.h"

#include "core/error.h"
#include "core/log.h"
#include "forensic/assets_directory.h"
#include "forensic/dowel_file.h"
#include "forensic/dowel_placement.h"
#include "forensic/landmark_catalogue.h"
#include "forensic/reference_network.h"
#include "mesh/mesh_reader.h"
#include "reconstruction/template_library.h"

namespace likeness::reconstruction {

forensic::TissueDepthLibrary depthLibrary(const std::vector<std::string>& tableFiles) {
    forensic::TissueDepthLibrary library =
        forensic::TissueDepthLibrary::loadDirectory(forensic::assetsDirectory() + "/tissue-depth");
    for (const std::string& path : tableFiles) library.addFile(path);  // Error names the file
    return library;
}

DepthVariant depthVariant(const forensic::TissueDepthLibrary& library, const VariantChoice& choice,
                          const std::vector<forensic::Dowel>& dowels, const forensic::DepthLookupOptions& options,
                          const std::string& context) {
    DepthVariant v;
    v.name = choice.name;
    v.tableId = library.resolve(choice.table).id();
    std::vector<std::string> names;
    for (std::size_t i = 0; i < dowels.size(); ++i) {
        if (dowels[i].depthMm) continue;
        if (dowels[i].name.empty())
            throw Error(context + ": dowel " + std::to_string(i) +
                        " has no name to look its depth up by and no depth_mm: give it a depth");
        names.push_back(dowels[i].name);
    }
    const forensic::DepthLookup lookup = forensic::lookupDepths(library, v.tableId, names, options);
    std::size_t next = 0;
    for (const forensic::Dowel& d : dowels) {
        if (d.depthMm) {
            v.depths.push_back(*d.depthMm);
            v.sources.push_back("dowel file");
            v.n.push_back(std::nullopt);
        } else {
            const forensic::LandmarkDepth& ld = lookup.depths[next++];
            v.depths.push_back(ld.depthMm);
            v.sources.push_back(ld.tableId);
            v.n.push_back(ld.n);
        }
    }
    v.fills = lookup.fills;
    return v;
}

namespace {

// Logs what validateDowels finds doubtful about the dowels with the first variant's depths.
void warnDoubtfulDowels(const Case& c, const forensic::PlacementOptions& placement) {
    forensic::DowelSet withDepths = c.dowels;
    for (std::size_t i = 0; i < withDepths.dowels.size(); ++i) withDepths.dowels[i].depthMm = c.variants[0].depths[i];
    for (const forensic::PlacementIssue& issue : forensic::validateDowels(*c.skull, withDepths, placement))
        logWarning(placement.context + ": " + issue.message);
}

}  // namespace

forensic::TissueDepthLibrary checkTables(const CaseInputs& in) {
    if (in.variants.empty()) throw Error("the case has no variants: choose at least one depth table");
    forensic::TissueDepthLibrary library = depthLibrary(in.tableFiles);
    for (const VariantChoice& v : in.variants) library.resolve(v.table);
    forensic::parseFillPolicy(in.fill);
    return library;
}

Case loadCase(const CaseInputs& in) {
    // Depth tables first: an unknown id fails before any heavy work.
    const forensic::TissueDepthLibrary library = checkTables(in);
    const forensic::FillPolicy fill = forensic::parseFillPolicy(in.fill);

    Case c;
    c.method = in.method;
    c.fillPolicy = in.fill;
    c.tableFiles = in.tableFiles;
    c.skullPath = in.skull;
    c.dowelsPath = in.dowelSet ? std::string() : in.dowels;
    c.projectPath = in.projectPath;
    c.dowels = in.dowelSet ? *in.dowelSet : forensic::readDowelFile(in.dowels);
    mesh::ReadOptions readOptions;
    readOptions.scale = in.skullScale;
    readOptions.expectSkull = true;
    c.skull = std::make_shared<const forensic::SkullModel>(mesh::readMesh(in.skull, readOptions));
    forensic::PlacementOptions placement;
    placement.context = in.dowelSet ? (in.projectPath.empty() ? "project" : in.projectPath) : in.dowels;
    c.snapMm = forensic::placeDowels(*c.skull, c.dowels, placement).snapDistanceMm;

    const std::string assets = forensic::assetsDirectory();
    const std::string catalogueName = c.dowels.landmarkSet.empty() ? "rhine" : c.dowels.landmarkSet;
    const forensic::LandmarkCatalogue catalogue = forensic::loadLandmarkCatalogue(assets, catalogueName);
    forensic::DepthLookupOptions lookupOptions;
    lookupOptions.fill = fill;
    lookupOptions.catalogue = &catalogue;
    for (const VariantChoice& v : in.variants)
        c.variants.push_back(depthVariant(library, v, c.dowels.dowels, lookupOptions, placement.context));
    warnDoubtfulDowels(c, placement);

    c.hspline = in.hspline;
    c.templateFree = in.templateFree;
    c.cylinderOutlines = in.cylinderOutlines;
    if (c.method == methods::Method::HSpline) {
        if (in.prior != "modes" && in.prior != "none")
            throw Error("prior '" + in.prior + "': expected modes or none");
        c.prior = in.prior;
        c.modeCount = in.modeCount;
        c.templatePath = resolveTemplate(in.templateHead, in.sampleDir);
        c.templateHead = std::make_shared<const methods::TemplateHead>(methods::readTemplate(c.templatePath));
    }
    if (c.method == methods::Method::TemplateFree)
        c.networkPath = in.network.empty() ? forensic::referenceNetworkFile(assets, catalogueName) : in.network;
    return c;
}

}  // namespace likeness::reconstruction
