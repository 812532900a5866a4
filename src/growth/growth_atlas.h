#pragma once
// A craniofacial growth atlas: mean distances and angles between cephalometric landmarks by age and
// sex, in the project's format ("format": "likeness-growth-atlas/1"; assets/growth/riolo.json
// holds Riolo et al. 1974, written by tools/import_riolo_atlas.py).

#include <string>
#include <vector>

namespace likeness::growth {

enum class Sex { Male, Female };

// One measure's figures for one sex, by ascending age.
struct AtlasSeries {
    std::vector<double> ages;  // years
    std::vector<double> means;
    std::vector<double> sds;
    std::vector<int> counts;  // subjects measured
};

struct AtlasMeasure {
    std::string code;                    // e.g. "ME-N"
    std::string name;                    // e.g. "Menton-Nasion"
    std::vector<std::string> landmarks;  // landmark codes: two for a distance, three for an angle (vertex second)
    AtlasSeries male, female;

    const AtlasSeries& series(Sex sex) const { return sex == Sex::Male ? male : female; }
};

struct AtlasLandmark {
    std::string code;        // e.g. "GO"
    std::string name;        // the growth landmark name it matches, e.g. "gonion"
    bool bilateral = false;  // also matches "<name>-l" and "<name>-r"
    std::string description;
};

struct GrowthAtlas {
    std::string id;
    std::string title;
    std::string citation;
    std::vector<AtlasLandmark> landmarks;
    std::vector<AtlasMeasure> distances;  // mm as measured (ratios between ages are what growth uses)
    std::vector<AtlasMeasure> angles;     // degrees

    const AtlasLandmark* landmark(const std::string& code) const;
};

// Reads and checks an atlas file (known landmark codes, ascending ages, matching array lengths); throws
// Error naming the file and the measure.
GrowthAtlas readGrowthAtlas(const std::string& path);

// The mean of `measure` at `age`, linear between the atlas ages. Throws Error (naming the measure and
// the atlas ages) outside them.
double atlasMean(const AtlasMeasure& measure, Sex sex, double age);

// "male" / "female"; parsing throws Error naming `context` otherwise.
std::string sexName(Sex sex);
Sex parseSex(const std::string& name, const std::string& context);

}  // namespace likeness::growth
