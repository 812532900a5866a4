#pragma once
// A seeded generator of random studio commands on the synthetic case's document (document_fixtures.h):
// dowel moves (some merging as one drag), turns, depths, extra dowels, data sets, the fit plan's tangents,
// variant switches, steps, the orientation and sculpt edits. Some of them are refused by design (a step
// still locked, a point off the skull, a dowel past the end). Shared by the command property test and the
// studio soak (tests/soak).

#include <memory>
#include <optional>
#include <random>

#include "document/case_commands.h"
#include "document/command.h"
#include "document/dowel_commands.h"
#include "document/sculpt_commands.h"

namespace likeness::document::test {

// One random command on `doc`, which must hold at least one dowel.
inline std::unique_ptr<Command> randomCommand(const Document& doc, std::mt19937& rng) {
    auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
    const std::size_t dowels = doc.project().dowels.size();
    const std::size_t i = pick(dowels);
    const Vec3 nudge(uniform(-3, 3), uniform(-3, 3), uniform(-3, 3));
    switch (pick(16)) {
        case 0:
        case 1:
            return moveDowel(i, doc.project().dowels[i].position + nudge, 1 + pick(2));  // may merge
        case 2:
            return setDowelDirection(i, Vec3(uniform(-0.3, 0.3), uniform(-0.3, 0.3), 1));
        case 3:
            return resetDowelDirection(i);
        case 4:
            return setDowelDepth(i, uniform(2, 15));
        case 5:
            return setDowelDepth(i, std::nullopt);  // fails on an unnamed dowel
        case 6:
            return addExtraDowel(doc.project().dowels[i].position + nudge, uniform(3, 9));
        case 7:
            return removeDowel(pick(dowels + 3));  // fails past the end
        case 8:
            return assignDataSet({i}, pick(2) ? "nose" : "standard");
        case 9:
            return setTangentFitting(pick(2) == 0);
        case 10:
            return setActiveVariant(pick(4) == 0 ? "robust" : pick(2) ? "obese" : "normal");
        case 11:
            return setStep(1 + static_cast<int>(pick(7)), pick(3) != 0);
        case 12:
            return orientSkull(Vec3(uniform(-1, 1), -1, 0), Vec3(0, 0, 1));
        case 13:
            return moveDowel(i, Vec3(500, 0, 0));  // misses the skull
        case 14:
            if (pick(4) == 0) return refineRegion(2, {{int(28 + pick(8)), int(26 + pick(8))}});
            return moveControlPoints(2, {int(28 + pick(8)), int(26 + pick(8))}, nudge, pick(2) ? 0.0 : 8.0, 3);
        default:
            return moveControlPoints(1, {int(14 + pick(4)), int(13 + pick(4))}, nudge, 12.0);
    }
}

}  // namespace likeness::document::test
