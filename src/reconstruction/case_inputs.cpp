#include "reconstruction/case_inputs.h"

#include "reconstruction/template_library.h"

#include "forensic/assets_directory.h"
#include "forensic/tissue_depth_library.h"

namespace likeness::reconstruction {

std::vector<VariantChoice> variantChoices(const std::string& table, const std::vector<std::string>& groups,
                                          const std::vector<std::string>& tables) {
    std::vector<std::string> ids = tables;
    if (ids.empty())
        for (const std::string& group : groups) ids.push_back(forensic::tableIdWithGroup(table, group));
    std::vector<VariantChoice> choices;
    for (const std::string& id : ids) {
        VariantChoice choice{forensic::tableLabel(id), id};
        for (const VariantChoice& other : choices)
            if (other.name == choice.name) choice.name = id;  // two tables with one label: use the id
        choices.push_back(choice);
    }
    return choices;
}

CaseInputs sampleCaseInputs(const std::string& sampleDir) {
    CaseInputs in;
    in.skull = sampleDir + "/skull.ply";
    in.templateHead = kDefaultTemplate;
    in.sampleDir = sampleDir;
    in.dowels = forensic::assetsDirectory() + "/cases/cgal-skull/dowels.json";
    in.variants = variantChoices("rhine:american-caucasian:male:normal", {"emaciated", "normal", "obese"});
    return in;
}

}  // namespace likeness::reconstruction
