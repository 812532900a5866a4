#include "studio/case_document.h"

#include "core/error.h"
#include "forensic/assets_directory.h"
#include "forensic/dowel_file.h"
#include "forensic/tissue_depth_library.h"
#include "studio/case_commands.h"
#include "studio/project_file.h"

namespace likeness::studio {

Document documentFromCase(const CaseFiles& files) {
    Project p;
    p.skull = SkullSource{MeshSource{absolutePath(files.skull), files.skullScale}, std::nullopt};
    p.templateHead = absolutePath(files.templateHead);
    const forensic::DowelSet dowels = forensic::readDowelFile(files.dowels);
    if (!dowels.landmarkSet.empty()) p.landmarkSet = dowels.landmarkSet;
    p.dowels = dowels.dowels;

    const std::string ownGroup = files.table.substr(files.table.rfind(':') + 1);
    for (const std::string& group : files.groups) {
        const std::string id = forensic::tableIdWithGroup(files.table, group);
        VariantChoice choice{forensic::tableLabel(id), id};
        for (const VariantChoice& other : p.variants.variants)
            if (other.name == choice.name) choice.name = id;  // two groups with one label: use the id
        if (group == ownGroup) p.variants.active = choice.name;
        p.variants.variants.push_back(choice);
    }
    if (p.variants.active.empty() && !p.variants.variants.empty()) p.variants.active = p.variants.variants[0].name;
    p.steps.current = 3;
    p.steps.complete = {1, 2};

    Document doc(std::move(p));
    doc.templateHead();  // unreadable files fail here, with their names
    for (const VariantChoice& v : doc.project().variants.variants) doc.depthLibrary().resolve(v.table);
    // The bases as placed on the skull; directions and depths stay as the file gives them.
    const std::vector<forensic::Dowel>& placed = doc.placedDowels();
    std::vector<forensic::Dowel> snapped = doc.project().dowels;
    for (std::size_t i = 0; i < snapped.size(); ++i) snapped[i].position = placed[i].position;
    doc.edit().dowels = std::move(snapped);
    doc.edit().orientation = orientationFromLandmarks(doc);
    return doc;
}

CaseFiles sampleCase(const std::string& sampleDir) {
    CaseFiles c;
    c.skull = sampleDir + "/skull.ply";
    c.templateHead = sampleDir + "/template.json";
    c.dowels = forensic::assetsDirectory() + "/cases/cgal-skull/dowels.json";
    return c;
}

}  // namespace likeness::studio
