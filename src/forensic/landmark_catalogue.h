#pragma once
// Landmark catalogues: the named craniofacial points a dowel can sit on (Rhine's 32, Manhein's 19
// points, Helmer's 34 points; seed 001 Appendices B–D), with a placement guide per point and the
// tissue-depth table row each one reads its depth from. Stored as JSON in assets/landmarks/.

#include <string>
#include <string_view>
#include <vector>

namespace likeness::forensic {

// Where a landmark lies: on the midline, or on the subject's own left or right.
enum class Side { Midline, Left, Right };

// "midline", "left" or "right".
std::string_view sideName(Side side);

// One catalogue entry. Bilateral points have two entries, `<point>-l` and `<point>-r`, with the
// same number and the same table row.
struct Landmark {
    std::string name;           // stable key, e.g. "supraorbital-l"
    int number = 0;             // point number as the source table prints it (Rhine skips 17)
    Side side = Side::Midline;  //
    std::string description;    // where the point lies on the bone and how to find it (placement guide)
    std::string tableLandmark;  // row key in the tissue-depth tables of tableSet(), e.g. "supraorbital"
};

// A catalogue file: {"format": "likeness-landmarks/1", "catalogue", "title", "source", "table_set",
// "landmarks": [{"name", "number", "side", "description", "table_landmark"}]}.
class LandmarkCatalogue {
  public:
    // Reads and checks a catalogue file. Throws Error "<path>: landmarks[i].field: <what>" for a
    // missing or mistyped field, a duplicate name, a bad side or a -l/-r suffix that contradicts it.
    static LandmarkCatalogue load(const std::string& path);

    const std::string& name() const { return name_; }          // e.g. "rhine"
    const std::string& title() const { return title_; }        // one line for listings
    const std::string& source() const { return source_; }      // citation of the numbering
    const std::string& tableSet() const { return tableSet_; }  // set key of the depth tables it maps to
    const std::string& file() const { return file_; }          // the path it was loaded from

    // Every entry in file order.
    const std::vector<Landmark>& landmarks() const { return landmarks_; }
    // Number of distinct points (a bilateral pair counts once): 21 for Rhine, 19 Manhein, 34 Helmer.
    std::size_t pointCount() const;

    // The entry called `name`, or nullptr.
    const Landmark* find(std::string_view name) const;
    // The entry called `name`; throws Error naming the catalogue when there is none.
    const Landmark& at(std::string_view name) const;

  private:
    std::string name_, title_, source_, tableSet_, file_;
    std::vector<Landmark> landmarks_;
};

// Loads `<assets>/landmarks/<name>.json` (name: rhine, manhein, helmer or a user catalogue).
LandmarkCatalogue loadLandmarkCatalogue(const std::string& assets, const std::string& name);

// Names of the catalogues in `<assets>/landmarks/`, sorted.
std::vector<std::string> landmarkCatalogueNames(const std::string& assets);

}  // namespace likeness::forensic
