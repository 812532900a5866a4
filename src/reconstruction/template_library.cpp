#include "reconstruction/template_library.h"

#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "forensic/assets_directory.h"

namespace likeness::reconstruction {

std::vector<TemplateEntry> templateLibrary(const std::string& sampleDir) {
    const std::string assets = forensic::assetsDirectory() + "/templates/";
    std::vector<TemplateEntry> library = {
        {"ict", assets + "ict-head.json", "ICT Face Model mean head with its identity modes (MIT)"},
        {"makehuman", assets + "makehuman-head.json", "MakeHuman default head (CC0)"}};
    std::string sample = sampleDir;
    if (sample.empty())
        if (const char* env = std::getenv("LIKENESS_SAMPLE_DIR"); env && *env) sample = env;
    if (!sample.empty())
        library.push_back({"cgal", sample + "/template.json", "CGAL's generic head (Debian libcgal-demo)"});
    return library;
}

bool isTemplateName(const std::string& name) { return name == "ict" || name == "makehuman" || name == "cgal"; }

std::string resolveTemplate(const std::string& nameOrFile, const std::string& sampleDir) {
    const std::vector<TemplateEntry> library = templateLibrary(sampleDir);
    for (const TemplateEntry& t : library)
        if (t.name == nameOrFile) {
            if (!std::filesystem::exists(t.path))
                throw Error("template '" + t.name + "': " + t.path + " not found" +
                            (t.name == "cgal" ? " (tools/setup.sh prepares it)" : ""));
            return t.path;
        }
    if (std::filesystem::exists(nameOrFile)) return nameOrFile;
    std::string names;
    for (const TemplateEntry& t : library) names += (names.empty() ? "" : ", ") + t.name;
    throw Error("template '" + nameOrFile + "': neither a file nor one of the templates (" + names + ")");
}

}  // namespace likeness::reconstruction
