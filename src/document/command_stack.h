#pragma once
// The undo history of one document: undo, redo, the clean state ("no unsaved changes") and the merging
// of successive drag events into one step. The autosave hook saves the project when its step changes
// (seed 001 saves at every step).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document/command.h"

namespace likeness::document {

class CommandStack {
  public:
    // The document is clean (as opened or created) to begin with.
    explicit CommandStack(Document& document);

    // Runs `command` and records it, merged into the last step when the two merge. A command that throws
    // (Error) is not recorded and the document is unchanged; the error propagates for the studio to show.
    void execute(std::unique_ptr<Command> command);
    bool canUndo() const { return index_ > 0; }
    bool canRedo() const { return index_ < commands_.size(); }
    void undo();
    void redo();
    // Names for the Edit menu ("Undo Move nasion"); empty when there is nothing to undo or redo.
    std::string undoName() const;
    std::string redoName() const;
    // Recorded steps (undone ones included until a new command replaces them).
    std::size_t size() const { return commands_.size(); }

    // Whether the document differs from its last save (a prompt before losing changes).
    bool dirty() const { return clean_ != index_; }
    void markClean();
    // Saves the document to `path` (atomically) and marks it clean.
    void save(const std::string& path);
    // The autosave hook, for the studio to call after every command, undo or redo: when the document's step
    // differs from the one at the last save and the document has a path, saves it there and returns true.
    bool autosaveOnStepChange();

    Document& document() { return document_; }

  private:
    Document& document_;
    std::vector<std::unique_ptr<Command>> commands_;
    std::size_t index_ = 0;             // commands_[0, index_) are done
    std::optional<std::size_t> clean_;  // index_ at the last save; empty when that state is gone
    int savedStep_ = 0;
};

}  // namespace likeness::document
