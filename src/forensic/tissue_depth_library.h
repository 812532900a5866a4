#pragma once
// All tissue-depth tables a case can choose from: the built-in ones of assets/tissue-depth/ and any
// CSV the user adds in the same columns. Tables are chosen by id.

#include <string>
#include <string_view>
#include <vector>

#include "forensic/tissue_depth_table.h"

namespace likeness::forensic {

class TissueDepthLibrary {
  public:
    // Loads every *.csv in `directory` (sorted by name), e.g. "<assets>/tissue-depth".
    static TissueDepthLibrary loadDirectory(const std::string& directory);

    // Adds the tables of one CSV. Throws Error naming both files when an id is already loaded.
    void addFile(const std::string& path);

    // Tables in load order.
    const std::vector<TissueDepthTable>& tables() const { return tables_; }
    // Every id in load order.
    std::vector<std::string> ids() const;

    // The table with this id (or with this transcribed id, see TissueDepthTable::transcribedId), or nullptr.
    const TissueDepthTable* find(std::string_view id) const;
    // The table with this id. Throws Error "unknown table id '<id>'; closest: a, b, c (N tables; ...)"
    // listing the nearest valid ids by edit distance.
    const TissueDepthTable& resolve(std::string_view id) const;

  private:
    std::vector<TissueDepthTable> tables_;
};

// The id with its last part (the build or age group) replaced: ("rhine:american-caucasian:male:normal",
// "obese") -> "rhine:american-caucasian:male:obese". Throws Error for an id without a group.
std::string tableIdWithGroup(const std::string& id, const std::string& group);

// A short label for a table id, for node and file names: its group, with every character other than a
// letter, a digit or '-' replaced by '-' ("...:male:19-34" -> "19-34").
std::string tableLabel(const std::string& id);

}  // namespace likeness::forensic
