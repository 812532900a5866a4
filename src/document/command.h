#pragma once
// An undoable edit of the document. The first redo() computes the change from the document as it is and
// validates it: a change that cannot be made (a bad file, a dowel that misses the skull, an unknown
// table) throws Error before anything changes. Later redo() calls re-apply the same recorded change, so
// redo after undo reaches the same state whatever the derived state is.

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "document/document.h"

namespace likeness::document {

class Command {
  public:
    virtual ~Command() = default;
    // What the undo menu shows, e.g. "Move nasion".
    virtual std::string name() const = 0;
    // Applies the change (see above). Throws Error, leaving the document unchanged, on the first call only.
    virtual void redo(Document& document) = 0;
    // Restores the document as it was before redo().
    virtual void undo(Document& document) = 0;
    // Absorbs `next`, executed right after this command, into this one undo step (the successive events of
    // one drag); returns false when the two do not merge.
    virtual bool merge(const Command& next) {
        (void)next;
        return false;
    }
};

// A command that replaces one part of the project (the member `part` of Project) by the value `compute`
// returns, and remembers the part before and after.
template <typename T>
class ReplaceCommand final : public Command {
  public:
    // `compute` gives the new value from the document as it is, throwing Error when the change cannot be
    // made. `mergeKey`: commands on the same part with the same non-empty key merge (one drag, one step).
    ReplaceCommand(std::string name, T project::Project::*part, std::function<T(const Document&)> compute,
                   std::string mergeKey = {})
        : name_(std::move(name)), part_(part), compute_(std::move(compute)), mergeKey_(std::move(mergeKey)) {}
    // `nameFor` names the command from the document before the change ("Move " + the dowel's name).
    ReplaceCommand(std::function<std::string(const Document&)> nameFor, T project::Project::*part,
                   std::function<T(const Document&)> compute, std::string mergeKey = {})
        : ReplaceCommand(std::string(), part, std::move(compute), std::move(mergeKey)) {
        nameFor_ = std::move(nameFor);
    }

    std::string name() const override { return name_; }
    void redo(Document& document) override {
        if (!after_) {
            T next = compute_(document);  // throws before anything changes
            if (nameFor_) name_ = nameFor_(document);
            before_ = document.project().*part_;
            after_ = std::move(next);
            compute_ = nullptr;
            nameFor_ = nullptr;
        }
        document.edit().*part_ = *after_;
    }
    void undo(Document& document) override { document.edit().*part_ = *before_; }
    bool merge(const Command& next) override {
        const auto* other = dynamic_cast<const ReplaceCommand<T>*>(&next);
        if (!other || mergeKey_.empty() || other->mergeKey_ != mergeKey_ || other->part_ != part_) return false;
        after_ = other->after_;
        return true;
    }

  private:
    std::string name_;
    T project::Project::*part_;
    std::function<T(const Document&)> compute_;
    std::function<std::string(const Document&)> nameFor_;
    std::string mergeKey_;
    std::optional<T> before_, after_;
};

// Shorthand for a ReplaceCommand (the part's type is deduced).
template <typename Name, typename T, typename Compute>
std::unique_ptr<Command> replacePart(Name name, T project::Project::*part, Compute compute, std::string mergeKey = {}) {
    return std::make_unique<ReplaceCommand<T>>(std::move(name), part, std::function<T(const Document&)>(compute),
                                               std::move(mergeKey));
}

}  // namespace likeness::document
