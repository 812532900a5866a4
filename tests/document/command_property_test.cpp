// Random sequences of commands, undo and redo (seeded): the document's saved form always equals the state
// the history says it is in, failed commands change nothing, and undoing everything returns the start.
#include <random>

#include <catch2/catch.hpp>

#include "core/error.h"
#include "document/case_commands.h"
#include "document/command_stack.h"
#include "document/document_fixtures.h"
#include "document/dowel_commands.h"
#include "document/sculpt_commands.h"

using namespace likeness;
using namespace likeness::document;
using namespace likeness::project;
using namespace likeness::document::test;

namespace {

// One random command on `doc` (some of them fail, e.g. a step still locked or a point off the skull).
std::unique_ptr<Command> randomCommand(const Document& doc, std::mt19937& rng) {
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

}  // namespace

TEST_CASE("Random commands with undo and redo keep the saved form equal to the history's state",
          "[studio][commands][property]") {
    TempFolder tmp("property");
    const CaseFiles files = writeSyntheticCase(tmp.path());
    for (unsigned seed : {1u, 2u, 3u}) {
        INFO("seed " << seed);
        std::mt19937 rng(seed);
        Document doc = documentFromCase(files);
        CommandStack stack(doc);
        std::vector<std::string> states{doc.savedForm()};  // states[k]: after k recorded steps
        std::size_t at = 0, clean = 0;
        int failures = 0, merges = 0, undos = 0, redos = 0;
        for (int step = 0; step < 120; ++step) {
            const int action = std::uniform_int_distribution<int>(0, 9)(rng);
            if (action < 2 && stack.canUndo()) {
                stack.undo();
                --at;
                ++undos;
                REQUIRE(doc.savedForm() == states[at]);
            } else if (action < 3 && stack.canRedo()) {
                stack.redo();
                ++at;
                ++redos;
                REQUIRE(doc.savedForm() == states[at]);
            } else if (action < 4) {
                stack.markClean();
                clean = at;
            } else {
                const std::size_t size = stack.size();
                try {
                    stack.execute(randomCommand(doc, rng));
                } catch (const Error&) {
                    ++failures;
                    REQUIRE(doc.savedForm() == states[at]);
                    REQUIRE(stack.size() == size);
                    continue;
                }
                if (stack.size() == at) {  // merged into the last step
                    ++merges;
                    states[at] = doc.savedForm();
                    if (clean == at) clean = std::size_t(-1);
                } else {
                    states.resize(at + 1);
                    states.push_back(doc.savedForm());
                    if (clean > at) clean = std::size_t(-1);
                    ++at;
                }
            }
            REQUIRE(stack.dirty() == (clean != at));
        }
        INFO(failures << " failures, " << merges << " merges, " << undos << " undos, " << redos << " redos");
        CHECK(failures > 0);
        CHECK(undos > 0);
        while (stack.canUndo()) stack.undo();
        CHECK(doc.savedForm() == states[0]);
        while (stack.canRedo()) stack.redo();
        CHECK(doc.savedForm() == states.back());
    }
}
