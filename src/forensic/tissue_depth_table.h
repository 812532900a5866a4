#pragma once
// One tissue-depth table: the mean soft-tissue depth (mm) per landmark for one population, sex and
// build or age group, read from the project's depth CSV (assets/tissue-depth/, format in the
// README). Damaged cells of the transcribed sources stay missing, with the reason kept.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace likeness::forensic {

// One landmark row of a table. Empty cells are std::nullopt.
struct DepthCell {
    std::string landmark;          // stable row key, e.g. "supraorbital"
    std::optional<int> number;     // landmark_no as printed
    std::string printedName;       // landmark_name as the source prints it
    std::optional<double> meanMm;  // the depth a dowel takes
    std::optional<double> sdMm;    // standard deviation (Manhein only)
    std::optional<double> minMm;   // range, where printed
    std::optional<double> maxMm;   //
    std::optional<int> n;          // sample size for this cell (footnotes can lower it below the table's N)
    std::string missingReason;     // why an empty value is empty (per field, '|'-separated)
    std::string note;              // repairs, doubts and failed checks on values that are present
};

// A table, identified by "<set>:<population_id>:<sex>:<group>", e.g. "rhine:american-caucasian:male:obese".
class TissueDepthTable {
  public:
    const std::string& id() const { return id_; }
    const std::string& set() const { return set_; }                    // rhine, manhein, helmer or a user set
    const std::string& populationId() const { return populationId_; }  // e.g. "american-black"
    const std::string& sex() const { return sex_; }                    // female or male
    const std::string& group() const { return group_; }                // build (Rhine) or age group
    const std::string& build() const { return build_; }                // emaciated|normal|obese, or empty
    const std::string& ageGroup() const { return ageGroup_; }      // as transcribed ("adult", "19-34", "unlabelled_2")
    const std::string& population() const { return population_; }  // as printed, e.g. "American Black"
    const std::string& source() const { return source_; }  // citation, e.g. "Manhein et al. 2000; thesis Table C1"
    const std::string& file() const { return file_; }      // the CSV it came from

    // The id under the transcribed age label when `group` was inferred from it (Helmer groups 2–5:
    // "helmer:white-european:male:unlabelled_2"), else empty.
    std::string transcribedId() const;

    // Rows in file order.
    const std::vector<DepthCell>& cells() const { return cells_; }
    // The row for `landmark` (a row key), or nullptr when the table has no such landmark.
    const DepthCell* cell(std::string_view landmark) const;
    // The mean depth in mm; nullopt when the table lacks the landmark or the cell is damaged.
    std::optional<double> depth(std::string_view landmark) const;
    // The table's N: the largest per-cell n (the column header's N); nullopt when no cell has one.
    std::optional<int> n() const;
    // Rows with a mean depth.
    std::size_t depthCount() const;

  private:
    friend std::vector<TissueDepthTable> readTissueDepthCsv(const std::string& path);
    std::string id_, set_, populationId_, sex_, group_, build_, ageGroup_, population_, source_, file_;
    std::vector<DepthCell> cells_;
};

// Reads every table in a depth CSV (a file may hold several). Required columns: set, population_id,
// sex, group, landmark, mean_mm; optional: the other columns of the format. Throws Error
// "<path>: line N: <what>" for a bad header, a wrong field count, a non-number, a negative depth,
// a bad key, a duplicate landmark in a table or columns that disagree within one table.
std::vector<TissueDepthTable> readTissueDepthCsv(const std::string& path);

}  // namespace likeness::forensic
