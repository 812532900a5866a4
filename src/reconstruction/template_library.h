#pragma once
// The template heads a case can name instead of giving a file:
//   ict        the ICT Face Model's mean head with its identity modes (the default; MIT, shipped in
//              assets/templates/ict-head.json with its notice)
//   makehuman  MakeHuman's default head (CC0, assets/templates/makehuman-head.json)
//   cgal       CGAL's generic head (Debian libcgal-demo), fitted by tools/setup.sh into
//              <sample folder>/template.json
// Anything else is a likeness-template/1 file.

#include <string>
#include <vector>

namespace likeness::reconstruction {

inline constexpr const char* kDefaultTemplate = "ict";

struct TemplateEntry {
    std::string name;
    std::string path;
    std::string description;
};

// `sampleDir`: the sample folder tools/setup.sh prepares (empty: $LIKENESS_SAMPLE_DIR, else no cgal entry).
std::vector<TemplateEntry> templateLibrary(const std::string& sampleDir = {});

// Whether `name` is one of the library's names (ict, makehuman, cgal).
bool isTemplateName(const std::string& name);

// The file for a library name, or `nameOrFile` itself when it is not one. Throws Error when it names
// neither an existing file nor a template of the library, listing the names.
std::string resolveTemplate(const std::string& nameOrFile, const std::string& sampleDir = {});

}  // namespace likeness::reconstruction
