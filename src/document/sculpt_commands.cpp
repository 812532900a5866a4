#include "document/sculpt_commands.h"

#include <algorithm>
#include <map>
#include <optional>

#include "core/error.h"
#include "document/sculpt.h"

namespace likeness::document {
namespace {

// Records, for the points it touches, their sculpt offsets before and after (an absent offset is nullopt),
// so undo restores the edits exactly (an offset that did not exist is removed again).
class MoveControlPointsCommand final : public Command {
  public:
    MoveControlPointsCommand(int level, project::ControlIndex centre, const Vec3& delta, double radius,
                             std::uint64_t drag)
        : level_(level), centre_(centre), delta_(delta), radius_(radius), drag_(drag) {}

    std::string name() const override { return "Sculpt level " + std::to_string(level_); }

    void redo(Document& document) override {
        if (!computed_) compute(document);
        set(document, after_);
    }
    void undo(Document& document) override { set(document, before_); }

    bool merge(const Command& next) override {
        const auto* other = dynamic_cast<const MoveControlPointsCommand*>(&next);
        if (!other || !drag_ || other->drag_ != drag_ || other->level_ != level_ || other->centre_ != centre_ ||
            other->radius_ != radius_)
            return false;
        for (const auto& [point, value] : other->after_) {
            if (!before_.count(point)) before_[point] = other->before_.at(point);
            after_[point] = value;
        }
        return true;
    }

  private:
    using Entries = std::map<project::ControlIndex, std::optional<Vec3>>;

    void compute(const Document& document) {
        if (!(delta_.norm() <= project::kMaxSculptOffsetMm) || !(radius_ >= 0 && radius_ <= project::kMaxSculptOffsetMm))
            throw Error("sculpt: the move and the radius must be finite and at most " +
                        std::to_string(int(project::kMaxSculptOffsetMm)) + " mm");
        if (document.project().plan.method != methods::Method::HSpline)
            throw Error(std::string("sculpt: the ") + methods::methodName(document.project().plan.method) +
                        " method's face has no control points; choose the H-spline method in step 3, Fit");
        const spline::HierarchicalSurface& surface = document.activeFace().surface;
        if (level_ < 0 || level_ >= surface.levelCount())
            throw Error("sculpt: the face has no level " + std::to_string(level_) + " (it has 0 to " +
                        std::to_string(surface.levelCount() - 1) + ")");
        const SoftSelection selection = softSelection(surface, level_, centre_, radius_);
        centre_ = selection.points.front();
        const auto levelEdits = document.project().sculpt.offsets.find(level_);
        Entries before, after;
        for (std::size_t k = 0; k < selection.points.size(); ++k) {
            const project::ControlIndex& p = selection.points[k];
            const Vec3 world = selection.weights[k] * delta_;
            // Level 0 moves in world space; finer levels in the local frame the offsets are stored in.
            const Vec3 added = level_ == 0 ? world : Vec3(surface.frame(level_, p[0], p[1]).transpose() * world);
            std::optional<Vec3> old;
            if (levelEdits != document.project().sculpt.offsets.end()) {
                const auto it = levelEdits->second.find(p);
                if (it != levelEdits->second.end()) old = it->second;
            }
            before[p] = old;
            after[p] = old.value_or(Vec3::Zero()) + added;
            if (after[p]->norm() > project::kMaxSculptOffsetMm)  // the project file would refuse it
                throw Error("sculpt: a control point would move more than " +
                            std::to_string(int(project::kMaxSculptOffsetMm)) + " mm in all");
        }
        before_ = std::move(before);
        after_ = std::move(after);
        computed_ = true;
    }

    void set(Document& document, const Entries& entries) const {
        auto& offsets = document.edit().sculpt.offsets;
        auto& level = offsets[level_];
        for (const auto& [point, value] : entries) {
            if (value)
                level[point] = *value;
            else
                level.erase(point);
        }
        if (level.empty()) offsets.erase(level_);
    }

    int level_;
    project::ControlIndex centre_;
    Vec3 delta_;
    double radius_;
    std::uint64_t drag_;
    bool computed_ = false;
    Entries before_, after_;
};

}  // namespace

std::unique_ptr<Command> moveControlPoints(int level, project::ControlIndex centre, const Vec3& delta, double radiusMm,
                                           std::uint64_t drag) {
    return std::make_unique<MoveControlPointsCommand>(level, centre, delta, radiusMm, drag);
}

std::unique_ptr<Command> refineRegion(int parentLevel, const std::vector<project::CellIndex>& cells) {
    return replacePart(
        "Refine level " + std::to_string(parentLevel), &project::Project::sculpt, [=](const Document& doc) {
            if (cells.empty()) throw Error("refine: no cells chosen");
            if (doc.project().plan.method != methods::Method::HSpline)
                throw Error(std::string("refine: the ") + methods::methodName(doc.project().plan.method) +
                            " method's face has no levels; choose the H-spline method in step 3, Fit");
            // The face's levels: the template's, and those earlier refinements added.
            const spline::HierarchicalSurface& head = doc.templateHead().surface;
            int levels = head.levelCount();
            for (const auto& [parent, refined] : doc.project().sculpt.refined) levels = std::max(levels, parent + 2);
            if (parentLevel < 0 || parentLevel >= levels)
                throw Error("refine: the face has no level " + std::to_string(parentLevel) + " (it has " +
                            std::to_string(levels) + ")");
            spline::SurfaceDomain domain = head.domain(0);
            for (int k = 0; k < parentLevel; ++k) domain = domain.refined();
            project::SculptEdits sculpt = doc.project().sculpt;
            for (const project::CellIndex& c : cells) {
                if (c[0] < 0 || c[0] >= domain.cellsU || c[1] < 0 || c[1] >= domain.cellsV)
                    throw Error("refine: cell (" + std::to_string(c[0]) + ", " + std::to_string(c[1]) +
                                ") is outside level " + std::to_string(parentLevel) + "'s " +
                                std::to_string(domain.cellsU) + " x " + std::to_string(domain.cellsV) + " cells");
                sculpt.refined[parentLevel].insert(c);
            }
            return sculpt;
        });
}

}  // namespace likeness::document
