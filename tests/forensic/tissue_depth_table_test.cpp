#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/error.h"
#include "forensic/assets_directory.h"
#include "forensic/tissue_depth_library.h"
#include "shared_data.h"
#include "tables_fixtures.h"

using namespace likeness;
using namespace likeness::forensic;

namespace {

TissueDepthLibrary builtIn() {
    return TissueDepthLibrary::loadDirectory(test::assets() + "/tissue-depth");
}

// Every table id with the N its column header prints (seed 001 Appendices B-D; NOTES.md section 4).
const std::map<std::string, int> kHeaderN = {
    {"rhine:american-caucasian:female:emaciated", 3},
    {"rhine:american-caucasian:male:emaciated", 3},
    {"rhine:american-caucasian:female:normal", 19},
    {"rhine:american-caucasian:male:normal", 37},
    {"rhine:american-caucasian:female:obese", 3},
    {"rhine:american-caucasian:male:obese", 8},
    {"rhine:american-black:female:emaciated", 5},
    {"rhine:american-black:male:emaciated", 4},
    {"rhine:american-black:female:normal", 10},
    {"rhine:american-black:male:normal", 27},
    {"rhine:american-black:female:obese", 2},
    {"rhine:american-black:male:obese", 1},
    {"manhein:black:female:19-34", 18},
    {"manhein:black:male:19-34", 19},
    {"manhein:black:female:35-45", 21},
    {"manhein:black:male:35-45", 3},
    {"manhein:black:female:45-55", 5},
    {"manhein:black:male:45-55", 0},  // column absent from the seed
    {"manhein:white:female:19-34", 52},
    {"manhein:white:male:19-34", 28},
    {"manhein:white:female:35-45", 15},
    {"manhein:white:male:35-45", 10},
    {"manhein:white:female:46-55", 6},
    {"manhein:white:male:46-55", 5},
    {"helmer:white-european:female:20-29", 12},
    {"helmer:white-european:male:20-29", 13},
    {"helmer:white-european:female:30-39", 13},
    {"helmer:white-european:male:30-39", 14},
    {"helmer:white-european:female:40-49", 11},
    {"helmer:white-european:male:40-49", 13},
    {"helmer:white-european:female:50-59", 15},
    {"helmer:white-european:male:50-59", 11},
    {"helmer:white-european:female:60+", 11},
    {"helmer:white-european:male:60+", 10},
};

// A plain CSV split for the reference files (quotes only around fields holding commas).
std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (char c : line) {
        if (c == '"')
            quoted = !quoted;
        else if (c == ',' && !quoted)
            out.emplace_back();
        else
            out.back() += c;
    }
    return out;
}

std::optional<double> parsed(const std::string& s) {
    if (s.empty()) return std::nullopt;
    return std::stod(s);
}

}  // namespace

TEST_CASE("every table id resolves, with the N of its column header", "[forensic][tables]") {
    const TissueDepthLibrary library = builtIn();
    CHECK(library.tables().size() == kHeaderN.size());
    const std::vector<std::string> ids = library.ids();
    CHECK(std::set<std::string>(ids.begin(), ids.end()).size() == ids.size());
    for (const auto& [id, n] : kHeaderN) {
        INFO(id);
        const TissueDepthTable& t = library.resolve(id);
        CHECK(t.id() == id);
        CHECK(t.n().value_or(0) == n);
        CHECK(t.cells().size() == (t.set() == "rhine" ? 21u : t.set() == "manhein" ? 19u : 34u));
        CHECK(!t.source().empty());
    }
    // Helmer's groups 2-5 are also found under their transcribed labels.
    CHECK(&library.resolve("helmer:white-european:male:unlabelled_2") ==
          &library.resolve("helmer:white-european:male:30-39"));
    CHECK(&library.resolve("helmer:white-european:female:unlabelled_5") ==
          &library.resolve("helmer:white-european:female:60+"));
    CHECK(library.resolve("helmer:white-european:female:60+").transcribedId() ==
          "helmer:white-european:female:unlabelled_5");
    CHECK(library.resolve("helmer:white-european:female:20-29").transcribedId().empty());
}

TEST_CASE("cells checked by hand against the seed's tables", "[forensic][tables]") {
    const TissueDepthLibrary library = builtIn();
    CHECK(library.resolve("rhine:american-caucasian:male:obese").depth("gonion") == 17.5);
    CHECK(library.resolve("rhine:american-caucasian:female:emaciated").depth("supraglabella") == 2.5);
    CHECK(library.resolve("rhine:american-black:male:obese").depth("occlusal-line") == 30.0);
    CHECK(library.resolve("rhine:american-black:female:normal").depth("sub-m2") == 17.0);
    const DepthCell* g = library.resolve("manhein:white:female:19-34").cell("glabella");
    REQUIRE(g);
    CHECK(g->meanMm == 4.8);
    CHECK(g->sdMm == 0.95);
    CHECK(g->minMm == 3.0);
    CHECK(g->maxMm == 7.0);
    CHECK(g->n == 52);
    // Repaired by re-segmentation, and N = 27 from the footnote (men with beards excluded).
    const DepthCell* fold = library.resolve("manhein:white:male:19-34").cell("chin-lip-fold");
    REQUIRE(fold);
    CHECK(fold->meanMm == 11.1);
    CHECK(fold->n == 27);
    CHECK_THAT(fold->note, Catch::Contains("repaired"));
    CHECK(library.resolve("helmer:white-european:female:20-29").depth("vertex") == 4.5);
    CHECK(library.resolve("helmer:white-european:male:60+").depth("gonion") == 14.4);
    CHECK(library.resolve("helmer:white-european:male:20-29").depth("nasal-bone") == 3.3);  // "33", decimal point lost
    // Kept as printed although doubtful; the note says so.
    const DepthCell* eye = library.resolve("manhein:black:male:19-34").cell("lateral-eye-orbit");
    REQUIRE(eye);
    CHECK(eye->meanMm == 8.4);
    CHECK_THAT(eye->note, Catch::Contains("kept as printed (doubt)"));
}

TEST_CASE("damaged cells stay missing, with the reason", "[forensic][tables]") {
    const TissueDepthLibrary library = builtIn();
    const TissueDepthTable& f = library.resolve("manhein:black:female:19-34");
    CHECK_FALSE(f.depth("nasion").has_value());
    CHECK(f.cell("nasion")->sdMm == 0.91);  // the SD survived
    CHECK_THAT(f.cell("nasion")->missingReason, Catch::Contains("mean:") && Catch::Contains("0.0"));
    const TissueDepthTable& m = library.resolve("manhein:black:male:45-55");
    CHECK(m.depthCount() == 0);
    CHECK_FALSE(m.n().has_value());
    for (const DepthCell& c : m.cells()) CHECK_THAT(c.missingReason, Catch::Contains("missing from the seed"));
    const TissueDepthTable& h = library.resolve("helmer:white-european:male:30-39");
    CHECK_FALSE(h.depth("opisthocranion").has_value());
    CHECK_FALSE(h.depth("zygomaxillare").has_value());  // "6.6", a garbage pattern; candidate 9.9 not used
    CHECK_THAT(h.cell("zygomaxillare")->missingReason, Catch::Contains("candidate 9.9") && Catch::Contains("not used"));
    CHECK_FALSE(h.depth("no-such-landmark").has_value());
    // Every empty mean in every table carries a reason.
    std::size_t missing = 0;
    for (const TissueDepthTable& t : library.tables())
        for (const DepthCell& c : t.cells())
            if (!c.meanMm) {
                ++missing;
                CHECK_FALSE(c.missingReason.empty());
            }
    CHECK(missing == 19 + 5 + 5 + 12 + 5 + 14 + 4);  // C1 absent column + C1, C2 means, D1 (+ row 34), D2 (+ row 34)
}

TEST_CASE("the asset tables hold exactly the values of the reference transcription", "[forensic][tables][shared]") {
    const std::string ref = (likeness::testing::sharedDataRoot() / ".." / "reference" / "tissue-depths").string();
    REQUIRE(std::filesystem::is_directory(ref));
    const TissueDepthLibrary library = builtIn();
    const std::map<std::string, std::string> files = {
        {"B1_rhine_american_caucasian.csv", "rhine:american-caucasian"},
        {"B2_rhine_american_black.csv", "rhine:american-black"},
        {"C1_manhein2000_black_normal_weight.csv", "manhein:black"},
        {"C2_manhein2000_white_normal_weight.csv", "manhein:white"},
        {"D1_helmer1984_white_european_groups1-3.csv", "helmer:white-european"},
        {"D2_helmer1984_white_european_groups4-5.csv", "helmer:white-european"}};
    std::size_t rows = 0;
    for (const auto& [file, prefix] : files) {
        std::ifstream in(ref + "/" + file);
        REQUIRE(in);
        std::string line;
        auto next = [&] {  // the reference files end their lines in CRLF
            if (!std::getline(in, line)) return false;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            return true;
        };
        REQUIRE(next());
        CHECK(line == "source,population,sex,build,age_group,landmark_no,landmark_name,mean_mm,sd_mm,min_mm,max_mm,n");
        while (next()) {
            const std::vector<std::string> f = split(line);
            REQUIRE(f.size() == 12);
            // Reference columns: 0 source, 2 sex, 3 build, 4 age_group, 5 landmark_no, 7-10 mean sd min max, 11 n.
            const std::string id = prefix + ":" + f[2] + ":" + (prefix.rfind("rhine", 0) == 0 ? f[3] : f[4]);
            const TissueDepthTable* t = library.find(id);
            INFO(file << " " << line);
            REQUIRE(t != nullptr);
            CHECK(t->source() == f[0]);
            const DepthCell* c = nullptr;
            for (const DepthCell& cell : t->cells())
                if (cell.number == std::stoi(f[5])) c = &cell;
            REQUIRE(c != nullptr);
            CHECK(c->printedName == f[6]);
            CHECK(c->meanMm == parsed(f[7]));
            CHECK(c->sdMm == parsed(f[8]));
            CHECK(c->minMm == parsed(f[9]));
            CHECK(c->maxMm == parsed(f[10]));
            CHECK(c->n == (f[11].empty() ? std::nullopt : std::optional<int>(std::stoi(f[11]))));
            ++rows;
        }
    }
    CHECK(rows == 126 + 126 + 114 + 114 + 204 + 136);
}

TEST_CASE("an unknown id is an error that lists the closest ids", "[forensic][tables]") {
    const TissueDepthLibrary library = builtIn();
    CHECK(library.find("rhine:american-caucasian:male:obeese") == nullptr);
    CHECK_THROWS_WITH(library.resolve("rhine:american-caucasian:male:obeese"),
                      Catch::Contains("unknown table id 'rhine:american-caucasian:male:obeese'") &&
                          Catch::Contains("closest: rhine:american-caucasian:male:obese"));
    CHECK_THROWS_WITH(library.resolve("helmer:white-european:male:30-40"),
                      Catch::Contains("helmer:white-european:male:30-39"));
}

TEST_CASE("a user CSV in the same columns loads next to the built-in tables", "[forensic][tables]") {
    const std::string path = test::writeTemp("user.csv",
                                             "set,population_id,sex,group,landmark,mean_mm,n,missing_reason\n"
                                             "lab,local,female,normal,nasion,6.1,40,\n"
                                             "lab,local,female,normal,gonion,,,probe slipped\n"
                                             "lab,local,male,normal,nasion,6.9,38,\n");
    TissueDepthLibrary library = builtIn();
    library.addFile(path);
    CHECK(library.tables().size() == kHeaderN.size() + 2);
    const TissueDepthTable& t = library.resolve("lab:local:female:normal");
    CHECK(t.file() == path);
    CHECK(t.depth("nasion") == 6.1);
    CHECK(t.n() == 40);
    CHECK_FALSE(t.depth("gonion").has_value());
    CHECK(t.cell("gonion")->missingReason == "probe slipped");
    CHECK(library.resolve("lab:local:male:normal").depth("nasion") == 6.9);
    CHECK_THROWS_WITH(library.addFile(path),
                      Catch::Contains("table id 'lab:local:female:normal' is already loaded from " + path));
}

TEST_CASE("a corrupt CSV gives an error naming the file and the line", "[forensic][tables]") {
    const std::string head = "set,population_id,sex,group,landmark,mean_mm\n";
    auto fails = [](const std::string& name, const std::string& text, const std::string& what) {
        const std::string path = test::writeTemp(name, text);
        INFO(name);
        CHECK_THROWS_WITH(readTissueDepthCsv(path), Catch::Contains(path) && Catch::Contains(what));
    };
    fails("columns.csv", head + "lab,local,male,normal,nasion,6.9\nlab,local,male,normal,gonion\n",
          "line 3: 5 fields, expected 6");
    fails("number.csv", head + "lab,local,male,normal,nasion,abc\n", "line 2: mean_mm 'abc' is not a number");
    fails("partial.csv", head + "lab,local,male,normal,nasion,6.9mm\n", "line 2: mean_mm '6.9mm' is not a number");
    fails("negative.csv", head + "lab,local,male,normal,nasion,-1\n", "line 2: mean_mm -1 is negative");
    fails("unknown.csv", "set,population_id,sex,group,landmark,mean_mm,depth\nlab,local,male,normal,nasion,6.9,1\n",
          "line 1: unknown column 'depth'");
    fails("required.csv", "set,population_id,sex,landmark,mean_mm\nlab,local,male,nasion,6.9\n",
          "line 1: missing column 'group'");
    fails("twice.csv", "set,population_id,sex,group,landmark,mean_mm,sex\n", "line 1: column 'sex' appears twice");
    fails("empty.csv", "", "line 1: expected a header row");
    fails("norows.csv", head, "no table rows");
    fails("sex.csv", head + "lab,local,m,normal,nasion,6.9\n", "line 2: sex 'm' is not female or male");
    fails("key.csv", head + "lab,local,male,normal,Nasion,6.9\n", "line 2: landmark 'Nasion'");
    fails("idpart.csv", head + "lab:x,local,male,normal,nasion,6.9\n", "line 2: set 'lab:x'");
    fails("duplicate.csv", head + "lab,local,male,normal,nasion,6.9\nlab,local,male,normal,nasion,7.0\n",
          "line 3: landmark 'nasion' appears twice in table lab:local:male:normal");
    fails("quote.csv", head + "lab,local,male,normal,\"nasion,6.9\n", "line 2: unterminated quoted field");
    fails("n.csv", "set,population_id,sex,group,landmark,mean_mm,n\nlab,local,male,normal,nasion,6.9,2.5\n",
          "line 2: n '2.5' is not a positive integer");
    fails("disagree.csv",
          "set,population_id,sex,group,landmark,mean_mm,source\nlab,local,male,normal,nasion,6.9,A\nlab,local,male,"
          "normal,gonion,9,B\n",
          "line 3: build, age_group, population and source must be the same");
    CHECK_THROWS_WITH(readTissueDepthCsv("/nonexistent/t.csv"), Catch::Contains("/nonexistent/t.csv"));
}

TEST_CASE("the assets directory: LIKENESS_ASSETS first, then the source tree", "[forensic][tables]") {
    const char* old = std::getenv("LIKENESS_ASSETS");
    const std::string saved = old ? old : "";
    ::unsetenv("LIKENESS_ASSETS");
    CHECK(std::filesystem::exists(assetsDirectory() + "/landmarks/rhine.json"));
    const std::string tmp = std::filesystem::temp_directory_path().string();
    ::setenv("LIKENESS_ASSETS", tmp.c_str(), 1);
    CHECK(assetsDirectory() == tmp);
    ::setenv("LIKENESS_ASSETS", "/nonexistent/assets", 1);
    CHECK_THROWS_WITH(assetsDirectory(), Catch::Contains("LIKENESS_ASSETS=/nonexistent/assets: not a directory"));
    if (old)
        ::setenv("LIKENESS_ASSETS", saved.c_str(), 1);
    else
        ::unsetenv("LIKENESS_ASSETS");
}
