// The studio soak (docs/testing.md, "Studio soak"): seeded random sequences of the studio's commands (place,
// move, tilt, depth, fit plan, sculpt, variants, growth), undo, redo, save and reopen on one document, for a
// given time, checked after every step against the document layer's invariants:
//   1. undoing everything since the last save gives exactly the saved bytes (and redoing it gives the state
//      before the check);
//   2. the project saved to a temporary file and read back has the text that was saved;
//   3. every vertex of the current face (and of the grown skull) and every dowel position and direction is
//      finite;
//   4. the peak resident memory (VmHWM) stays under a bound;
//   5. a refused command (likeness::Error) leaves the document's text and its history unchanged.
// A violation prints the seed, the step and the steps so far (the run replays with the same seed) and
// exits 1. Links only GL-free libraries.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "document/case_commands.h"
#include "document/command_stack.h"
#include "document/document_fixtures.h"
#include "document/dowel_commands.h"
#include "document/growth_commands.h"
#include "document/random_commands.h"
#include "document/sculpt_commands.h"
#include "growth/growth_landmark_file.h"
#include "growth/growth_weights_file.h"
#include "project/project_file.h"

namespace likeness::document::soak {
namespace {

using test::TempFolder;

struct Options {
    double seconds = 10;     // how long to run (the last step may overrun by one fit)
    long maxSteps = -1;      // stop after this many steps too (-1: no limit)
    unsigned seed = 0;       // 0: from the clock (printed)
    std::string fixture;     // "sample" (the sample case, when prepared) or "synthetic"; empty: sample if any
    double maxRssMb = 2048;  // the bound of invariant 4
    bool verbose = false;    // print every step
};

void usage() {
    std::cout << "likeness_soak [--seconds N] [--steps N] [--seed S] [--case sample|synthetic] [--max-rss-mb M]"
                 " [--verbose]\n"
                 "  Runs random studio commands, undo, redo, save and reopen for N seconds (default 10), checking\n"
                 "  the document's invariants after every step; exits 1 with the seed and steps on a violation.\n"
                 "  The sample case is read from LIKENESS_SAMPLE_DIR (tools/setup.sh prepares it).\n";
}

Options parseOptions(int argc, char** argv) {
    Options o;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        auto value = [&]() -> std::string {
            if (k + 1 >= argc) throw Error(a + " needs a value");
            return argv[++k];
        };
        if (a == "--seconds")
            o.seconds = std::stod(value());
        else if (a == "--steps")
            o.maxSteps = std::stol(value());
        else if (a == "--seed")
            o.seed = static_cast<unsigned>(std::stoul(value()));
        else if (a == "--case")
            o.fixture = value();
        else if (a == "--max-rss-mb")
            o.maxRssMb = std::stod(value());
        else if (a == "--verbose")
            o.verbose = true;
        else if (a == "--help" || a == "-h") {
            usage();
            std::exit(0);
        } else {
            throw Error("unknown option " + a + " (--help lists them)");
        }
    }
    if (o.fixture.empty()) o.fixture = test::sampleDirectory().empty() ? "synthetic" : "sample";
    if (o.fixture != "sample" && o.fixture != "synthetic") throw Error("--case: sample or synthetic");
    if (o.fixture == "sample" && test::sampleDirectory().empty())
        throw Error("--case sample: the sample case is not prepared (LIKENESS_SAMPLE_DIR; tools/setup.sh)");
    if (o.seed == 0)
        o.seed = static_cast<unsigned>(std::chrono::steady_clock::now().time_since_epoch().count() % 2147483647) + 1;
    return o;
}

// The peak resident set of this process, MB (VmHWM of /proc/self/status; 0 where there is none).
double peakRssMb() {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
    return 0;
}

struct Figures {
    long steps = 0, applied = 0, refused = 0, merged = 0, undos = 0, redos = 0, saves = 0, reopens = 0;
    long facesRefused = 0;
    double seconds = 0, slowestStepMs = 0;
};

class Soak {
  public:
    Soak(const Options& options, const project::CaseFiles& files, const TempFolder& tmp)
        : options_(options),
          rng_(options.seed),
          tmp_(tmp),
          projectPath_(tmp.file("soak.likeness.json")),
          probePath_(tmp.file("probe.likeness.json")) {
        doc_ = std::make_unique<Document>(documentFromCase(files));
        stack_ = std::make_unique<CommandStack>(*doc_);
        stack_->save(projectPath_);
        saved_ = state(*doc_);
        states_ = {saved_};
    }

    // Runs until the time or the step count is up; returns the figures. Exits 1 on a violation.
    Figures run() {
        const auto start = std::chrono::steady_clock::now();
        auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
        while (elapsed() < options_.seconds && (options_.maxSteps < 0 || figures_.steps < options_.maxSteps)) {
            const double before = elapsed();
            try {
                step();
                check();
            } catch (const std::exception& e) {  // commands' refusals are caught in execute(): this is anything else
                fail(std::string("an unexpected error: ") + e.what());
            }
            ++figures_.steps;
            figures_.slowestStepMs = std::max(figures_.slowestStepMs, 1000.0 * (elapsed() - before));
        }
        figures_.seconds = elapsed();
        return figures_;
    }

  private:
    // ===== The steps =====
    double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
    std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }

    void log(const std::string& what) {
        log_.push_back(std::to_string(figures_.steps) + ": " + what);
        if (options_.verbose) std::cout << log_.back() << std::endl;
    }

    void step() {
        const std::size_t action = dragLeft_ > 0 ? 28 : pick(100);  // a drag goes on to its end
        if (action < 12) {
            if (!stack_->canUndo()) return log("undo (nothing to undo)");
            log("undo " + stack_->undoName());
            stack_->undo();
            --at_;
            ++figures_.undos;
            expectState(states_[at_], "undo");
        } else if (action < 18) {
            if (!stack_->canRedo()) return log("redo (nothing to redo)");
            log("redo " + stack_->redoName());
            stack_->redo();
            ++at_;
            ++figures_.redos;
            expectState(states_[at_], "redo");
        } else if (action < 23) {
            save();
        } else if (action < 25) {
            reopen();
        } else {
            std::unique_ptr<Command> next;
            try {
                next = command(action);
            } catch (const Error& e) {  // e.g. the Growth workspace's skull cannot be read
                ++figures_.refused;
                return log("refused before a command: " + std::string(e.what()).substr(0, 160));
            }
            execute(std::move(next));
        }
    }

    void save() {
        log("save");
        stack_->save(projectPath_);
        saved_ = state(*doc_);
        if (saved_ != states_[at_]) expectState(states_[at_], "a save");  // a save changes nothing but the file
        if (test::readText(projectPath_) != doc_->savedForm()) fail("the saved file differs from the saved form");
        clean_ = at_;
        ++figures_.saves;
        if (stack_->dirty()) fail("the document is dirty right after a save");
    }

    // Opens the last saved file in place of the document (its changes since and its history are gone).
    void reopen() {
        log("reopen");
        stack_.reset();
        doc_ = std::make_unique<Document>(Document::open(projectPath_));
        stack_ = std::make_unique<CommandStack>(*doc_);
        states_ = {saved_};
        at_ = clean_ = 0;
        ++figures_.reopens;
        expectState(saved_, "reopen");
    }

    // The heavier commands (fit plan, variants, sculpt, growth) and the property test's generator.
    std::unique_ptr<Command> command(std::size_t action) {
        const project::Project& p = doc_->project();
        if (p.dowels.size() < 8 || action < 28) return placeCommand();
        if (action < 31) return dragCommand();
        if (action < 34) return planCommand();
        if (action < 37) return variantsCommand();
        if (action < 45) return sculptCommand();
        if (action < 50) return tiltCommand();
        if (action < 60) return growthCommand();
        return test::randomCommand(*doc_, rng_);
    }

    std::unique_ptr<Command> placeCommand() {
        const auto& landmarks = doc_->catalogue().landmarks();
        const std::string& name = landmarks[pick(landmarks.size())].name;
        const auto& dowels = doc_->project().dowels;
        Vec3 near = dowels.empty() ? Vec3::Zero() : dowels[pick(dowels.size())].position;
        for (const forensic::Dowel& d : dowels)
            if (d.name == name) near = d.position;
        return placeDowel(name, near + Vec3(uniform(-2, 2), uniform(-2, 2), uniform(-2, 2)));
    }

    // One event of a mouse drag of a dowel: successive events of one drag merge into one undo step.
    std::unique_ptr<Command> dragCommand() {
        const auto& dowels = doc_->project().dowels;
        if (dragLeft_ == 0 || dragIndex_ >= dowels.size()) {  // a new drag of 2 to 6 events
            dragIndex_ = pick(dowels.size());
            ++dragId_;
            dragLeft_ = 2 + pick(5);
        }
        --dragLeft_;
        return moveDowel(dragIndex_, dowels[dragIndex_].position + Vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)),
                         dragId_);
    }

    std::unique_ptr<Command> tiltCommand() {
        const std::size_t i = pick(doc_->project().dowels.size());
        const double tilt = pick(10) == 0 ? uniform(80, 120) : uniform(0, 30);
        return setDowelDirection(i, dowelDirectionFromAngles(*doc_, i, tilt, uniform(-180, 180)), 1 + pick(2));
    }

    std::unique_ptr<Command> planCommand() {
        const int levels = doc_->templateHead().surface.levelCount();
        project::PlanSpec plan = doc_->project().plan;
        switch (pick(5)) {
            case 0:
                plan.steps.clear();  // the template's default plan
                break;
            case 1:
                plan.steps.clear();
                for (int level = 0; level < levels; ++level)
                    if (level == 0 || pick(3) != 0) plan.steps.push_back({level, uniform(0.3, 1.0)});
                break;
            case 2:
                plan.dataSetLevels["nose"] = {static_cast<int>(pick(static_cast<std::size_t>(levels)))};
                break;
            case 3:
                plan.extraDowels = !plan.extraDowels;
                break;
            default:
                plan.steps = {{levels + static_cast<int>(pick(3)), pick(2) ? 0.0 : 0.5}};  // refused
        }
        return setPlan(plan);
    }

    std::unique_ptr<Command> variantsCommand() {
        project::VariantSet v = doc_->project().variants;
        const char* groups[] = {"emaciated", "normal", "obese"};
        v.variants.clear();
        for (const char* g : groups)
            if (pick(3) != 0) v.variants.push_back({g, std::string("rhine:american-caucasian:male:") + g});
        if (v.variants.empty() || pick(8) == 0) v.variants.push_back({"other", "rhine:no-such-table"});  // refused
        v.active = v.variants[pick(v.variants.size())].name;
        if (pick(6) == 0) v.fill = pick(2) ? "nearest" : "none";
        return setVariants(v);
    }

    std::unique_ptr<Command> sculptCommand() {
        const Face* face = currentFace();
        if (!face || face->surface.levelCount() == 0) return test::randomCommand(*doc_, rng_);
        const int level = static_cast<int>(pick(static_cast<std::size_t>(face->surface.levelCount())));
        if (pick(5) == 0) {
            const spline::SurfaceDomain& d = face->surface.domain(level);
            const int cu = static_cast<int>(pick(static_cast<std::size_t>(d.cellsU + 1)));  // one past: refused
            const int cv = static_cast<int>(pick(static_cast<std::size_t>(d.cellsV)));
            return refineRegion(level, {{cu, cv}});
        }
        const auto points = face->surface.activeControlPoints(level);
        if (points.empty()) return test::randomCommand(*doc_, rng_);
        const Vec3 delta(uniform(-2, 2), uniform(-2, 2), uniform(-2, 2));
        return moveControlPoints(level, points[pick(points.size())], delta, pick(2) ? 0.0 : uniform(2, 15),
                                 1 + pick(2));
    }

    std::unique_ptr<Command> growthCommand() {
        const auto& g = doc_->project().growth;
        if (!g || pick(40) == 0) return startGrowth(std::nullopt, {}, {}, project::GrowthAges{6, 12});
        const mesh::TriangleMesh& mesh = doc_->growthSkull().mesh();
        const auto& landmarks = g->landmarks.landmarks;
        const int vertex = static_cast<int>(pick(mesh.vertexCount()));
        if (landmarks.empty() || pick(8) == 0) return addGrowthLandmark("l" + std::to_string(pick(6)), vertex);
        const std::string& name = landmarks[pick(landmarks.size())].name;
        const Vec3 at = mesh.positions[static_cast<std::size_t>(landmarks[0].vertex)];
        const WeightLayer layer = pick(2) ? WeightLayer::Expansion : WeightLayer::Shift;
        switch (pick(12)) {
            case 0:
            case 1:
                return setLandmarkPosition(name, pick(2) ? g->ages.to : uniform(0, 20),
                                           at + Vec3(uniform(-4, 4), uniform(-4, 4), uniform(-4, 4)), 1 + pick(2));
            case 2:
            case 3: {
                growth::BrushDab dab;
                dab.center = mesh.positions[static_cast<std::size_t>(vertex)];
                dab.radiusMm = uniform(3, 20);
                dab.strength = uniform(0, 1);
                dab.mode = static_cast<growth::BrushMode>(pick(3));
                return paintWeights(name, layer, dab, 1 + pick(2));
            }
            case 4:
                return floodWeights(name, layer, static_cast<float>(uniform(0, 1)));
            case 5:
                if (pick(4) != 0) return setGrowthAges({uniform(4, 8), uniform(8, 16)}, 1 + pick(2));
                return setGrowthAges({uniform(0, 10), 200}, 0);  // refused
            case 6: {
                growth::AutoWeightOptions o;
                o.radiusMm = uniform(20, 60);
                o.expansionShare = uniform(0, 1);
                return automaticGrowthWeights(o);
            }
            case 7:
                return renameGrowthLandmark(name, "l" + std::to_string(pick(6)));  // refused for a name in use
            case 8:
                return removeGrowthLandmark(name);
            case 9:
                if (pick(10) == 0) return useGrownSkull();  // writes a mesh and replaces the skull: rare
                [[fallthrough]];
            default:
                return addGrowthLandmark("l" + std::to_string(pick(6)), vertex);
        }
    }

    // Runs `command`, keeping the model of the history (states_, at_, clean_) and checking invariant 5.
    void execute(std::unique_ptr<Command> command) {
        const std::string before = states_[at_];
        const std::size_t size = stack_->size();
        try {
            stack_->execute(std::move(command));
        } catch (const Error& e) {
            ++figures_.refused;
            log("refused: " + std::string(e.what()).substr(0, 160));
            expectState(before, "a refused command");
            if (stack_->size() != size) fail("a refused command changed the history");
            return;
        } catch (const std::exception& e) {
            log(std::string("threw ") + e.what());
            fail("a command threw something other than likeness::Error (the studio would not show it as a message)");
        }
        ++figures_.applied;
        const std::string after = state(*doc_);
        if (stack_->size() == at_) {  // merged into the last step
            log("merged " + stack_->undoName());
            ++figures_.merged;
            states_[at_] = after;
            if (clean_ == at_) clean_ = kGone;
        } else {
            log(stack_->undoName());
            states_.resize(at_ + 1);
            states_.push_back(after);
            if (clean_ != kGone && clean_ > at_) clean_ = kGone;
            ++at_;
        }
    }

    // ===== The invariants =====
    void check() {
        if (stack_->dirty() != (clean_ != at_)) fail("the history's dirty flag disagrees with the saves");
        checkUndoToSave();
        checkRoundTrip();
        checkFinite();
        const double rss = peakRssMb();
        if (rss > options_.maxRssMb)
            fail("peak resident memory " + std::to_string(rss) + " MB is above " + std::to_string(options_.maxRssMb));
    }

    // 1: undo (or redo) to the last save gives its bytes; going back gives the state before.
    void checkUndoToSave() {
        if (clean_ == kGone) return;
        const std::size_t from = at_;
        travel(clean_);
        expectState(saved_, "undoing (or redoing) to the last save");
        travel(from);
        expectState(states_[at_], "redoing (or undoing) back from the last save");
    }

    // Undoes or redoes to step `to` of the history.
    void travel(std::size_t to) {
        for (; at_ > to; --at_) stack_->undo();
        for (; at_ < to; ++at_) stack_->redo();
    }

    // 2: a copy saved to a temporary file reads back with the same text (and growth files).
    void checkRoundTrip() {
        project::Project copy = doc_->project();
        if (copy.growth) {
            copy.growth->landmarksFile = project::defaultGrowthFile(probePath_, "landmarks");
            copy.growth->weightsFile = project::defaultGrowthFile(probePath_, "weights");
        }
        project::writeProject(probePath_, copy);
        const std::string written = projectState(copy, project::projectFolder(probePath_));
        const project::Project read = project::readProject(probePath_);
        if (projectState(read, project::projectFolder(probePath_)) != written)
            fail("the project saved to " + probePath_ + " reads back different");
    }

    // 3: finite dowels, face and grown skull.
    void checkFinite() {
        for (const forensic::Dowel& d : doc_->project().dowels)
            if (!d.position.allFinite() || (d.hasDirection && !d.direction.allFinite()))
                fail("dowel '" + d.name + "' has a non-finite position or direction");
        try {
            for (const forensic::Dowel& d : doc_->placedDowels())
                if (!d.position.allFinite() || !d.direction.allFinite())
                    fail("placed dowel '" + d.name + "' has a non-finite position or direction");
        } catch (const Error&) {
        }
        if (const Face* face = currentFace()) {
            for (const Vec3& p : face->mesh.positions)
                if (!p.allFinite()) fail("the face of variant '" + face->variant + "' has a non-finite vertex");
            for (const Vec3& t : face->fitted.tips)
                if (!t.allFinite()) fail("the face of variant '" + face->variant + "' has a non-finite tip");
        }
        if (doc_->project().growth) {
            try {
                for (const Vec3& p : doc_->grownSkull().mesh.positions)
                    if (!p.allFinite()) fail("the grown skull has a non-finite vertex");
            } catch (const Error& e) {
                log(std::string("grown skull refused: ") + e.what());
            }
        }
    }

    // The active face, or null when the document cannot make one (a message the studio shows).
    const Face* currentFace() {
        try {
            return &doc_->activeFace();
        } catch (const Error& e) {
            ++figures_.facesRefused;
            log(std::string("no face: ") + std::string(e.what()).substr(0, 160));
            return nullptr;
        }
    }

    // ===== The state compared =====
    // The project's text as saved next to `folder`, with its growth landmarks and weights as their files say.
    std::string projectState(const project::Project& p, const std::string& folder) {
        std::string text = project::projectText(p, folder);
        if (p.growth) text += growthText(*p.growth);
        return text;
    }
    // The growth part's landmarks and weights as their files hold them.
    std::string growthText(const project::GrowthPart& g) {
        const std::string landmarks = tmp_.file("state.landmarks.json"), weights = tmp_.file("state.weights.json");
        growth::GrowthLandmarkSet set = g.landmarks;
        set.mesh.clear();  // the file names the mesh it was saved with
        growth::writeGrowthLandmarks(landmarks, set);
        std::string text = "\n" + test::readText(landmarks);
        if (g.layers.weights.vertexCount > 0) {
            growth::writeGrowthWeights(weights, g.layers.weights);
            text += "\n" + test::readText(weights);
        }
        return text;
    }
    // The document's saved form (what a save writes to its path) with its growth landmarks and weights.
    std::string state(const Document& doc) {
        std::string text = doc.savedForm();
        if (const auto& g = doc.project().growth) text += growthText(*g);
        return text;
    }

    void expectState(const std::string& expected, const std::string& after) {
        const std::string now = state(*doc_);
        if (now == expected) return;
        std::size_t k = 0;
        while (k < now.size() && k < expected.size() && now[k] == expected[k]) ++k;
        const std::size_t from = k > 120 ? k - 120 : 0;
        fail("after " + after + " the project is not the one expected; first difference at byte " + std::to_string(k) +
             ":\n  expected ..." + expected.substr(from, 240) + "\n  found    ..." + now.substr(from, 240));
    }

    [[noreturn]] void fail(const std::string& what) {
        std::cerr << "\nINVARIANT VIOLATED at step " << figures_.steps << " (seed " << options_.seed << ", case "
                  << options_.fixture << "): " << what << "\nreplay: likeness_soak --seed " << options_.seed
                  << " --case " << options_.fixture << " --steps " << figures_.steps + 1
                  << " --seconds 1e9\nthe project files are kept in " << tmp_.path().string()
                  << "\nthe steps so far:\n";
        for (const std::string& line : log_) std::cerr << "  " << line << "\n";
        std::exit(1);
    }

    static constexpr std::size_t kGone = std::size_t(-1);
    Options options_;
    std::mt19937 rng_;
    const TempFolder& tmp_;
    std::string projectPath_, probePath_;
    std::unique_ptr<Document> doc_;
    std::unique_ptr<CommandStack> stack_;
    std::string saved_;                // the state at the last save
    std::vector<std::string> states_;  // states_[k]: after k recorded steps of the current history
    std::size_t at_ = 0, clean_ = 0;   // the steps done; the step of the last save (kGone: not in the history)
    std::size_t dragIndex_ = std::size_t(-1), dragLeft_ = 0;  // the dowel being dragged, its events to come
    std::uint64_t dragId_ = 100;  // its drag (ids the generator of the property test does not use)
    Figures figures_;
    std::vector<std::string> log_;
};

void printFigures(const Options& o, const Figures& f) {
    std::printf("\nstudio soak: case %s, seed %u\n", o.fixture.c_str(), o.seed);
    std::printf("| %-26s | %12s |\n|%s|%s|\n", "figure", "value", std::string(28, '-').c_str(),
                std::string(14, '-').c_str());
    auto row = [](const char* name, const std::string& value) {
        std::printf("| %-26s | %12s |\n", name, value.c_str());
    };
    char buf[64];
    row("steps", std::to_string(f.steps));
    row("commands applied", std::to_string(f.applied));
    row("  of which merged", std::to_string(f.merged));
    row("commands refused", std::to_string(f.refused));
    row("undos", std::to_string(f.undos));
    row("redos", std::to_string(f.redos));
    row("saves", std::to_string(f.saves));
    row("reopens", std::to_string(f.reopens));
    row("steps without a face", std::to_string(f.facesRefused));
    std::snprintf(buf, sizeof buf, "%.0f", peakRssMb());
    row("peak RSS (MB)", buf);
    std::snprintf(buf, sizeof buf, "%.1f", f.seconds);
    row("seconds", buf);
    std::snprintf(buf, sizeof buf, "%.2f", f.steps / std::max(f.seconds, 1e-9));
    row("steps per second", buf);
    std::snprintf(buf, sizeof buf, "%.0f", f.slowestStepMs);
    row("slowest step (ms)", buf);
}

}  // namespace
}  // namespace likeness::document::soak

int main(int argc, char** argv) {
    using namespace likeness;
    using namespace likeness::document;
    try {
        const soak::Options options = soak::parseOptions(argc, argv);
        std::printf("studio soak: case %s, seed %u, %.0f s\n", options.fixture.c_str(), options.seed, options.seconds);
        std::fflush(stdout);
        test::TempFolder tmp("soak");
        const project::CaseFiles files = options.fixture == "sample" ? project::sampleCase(test::sampleDirectory())
                                                                     : test::writeSyntheticCase(tmp.path());
        soak::Soak soak(options, files, tmp);
        const soak::Figures figures = soak.run();
        soak::printFigures(options, figures);
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "likeness_soak: " << e.what() << "\n";
        return 2;
    }
}
