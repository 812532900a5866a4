#include "document/command_stack.h"

namespace likeness::document {

CommandStack::CommandStack(Document& document)
    : document_(document), clean_(0), savedStep_(document.project().steps.current) {}

void CommandStack::execute(std::unique_ptr<Command> command) {
    command->redo(document_);
    if (index_ == commands_.size() && index_ > 0 && commands_[index_ - 1]->merge(*command)) {
        if (clean_ == index_) clean_.reset();  // the saved state was the one before the merged step's end
        return;
    }
    commands_.resize(index_);
    if (clean_ && *clean_ > index_) clean_.reset();
    commands_.push_back(std::move(command));
    ++index_;
}

void CommandStack::undo() {
    if (!canUndo()) return;
    commands_[--index_]->undo(document_);
}

void CommandStack::redo() {
    if (!canRedo()) return;
    commands_[index_++]->redo(document_);
}

std::string CommandStack::undoName() const {
    return canUndo() ? commands_[index_ - 1]->name() : std::string();
}

std::string CommandStack::redoName() const {
    return canRedo() ? commands_[index_]->name() : std::string();
}

void CommandStack::markClean() {
    clean_ = index_;
}

void CommandStack::save(const std::string& path) {
    document_.save(path);
    markClean();
    savedStep_ = document_.project().steps.current;
}

bool CommandStack::autosaveOnStepChange() {
    if (document_.project().steps.current == savedStep_ || document_.path().empty()) return false;
    save(document_.path());
    return true;
}

}  // namespace likeness::document
