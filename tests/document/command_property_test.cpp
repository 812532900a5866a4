// Random sequences of commands, undo and redo (seeded): the document's saved form always equals the state
// the history says it is in, failed commands change nothing, and undoing everything returns the start.
#include <random>

#include <catch2/catch.hpp>

#include "core/error.h"
#include "document/command_stack.h"
#include "document/document_fixtures.h"
#include "document/random_commands.h"

using namespace likeness;
using namespace likeness::document;
using namespace likeness::project;
using namespace likeness::document::test;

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
