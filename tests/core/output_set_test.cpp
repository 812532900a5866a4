#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/output_set.h"

using namespace likeness;
namespace fs = std::filesystem;

namespace {

fs::path freshFolder(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::size_t fileCount(const fs::path& dir) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
    return n;
}

}  // namespace

TEST_CASE("an output set puts every output in place together, or none", "[core][outputs]") {
    const fs::path dir = freshFolder("likeness_output_set_test");
    const std::string face = (dir / "face.ply").string(), report = (dir / "report.json").string();
    writeFileAtomic(face, std::string("old face"));
    writeFileAtomic(report, std::string("old report"));
    {
        OutputSet outputs;
        const std::string f = outputs.stage(face);
        CHECK(fs::path(f).extension() == ".ply");  // writers choose the format by extension
        CHECK(fs::path(f).parent_path() == dir);
        writeFileAtomic(f, std::string("new face"));
        // The report is never written (the command failed): nothing is replaced, no temporary is left.
        outputs.stage(report);
        CHECK_THROWS_WITH(outputs.commit(), Catch::Contains("report.json: was not written"));
    }
    CHECK(readFile(face) == "old face");
    CHECK(readFile(report) == "old report");
    CHECK(fileCount(dir) == 2);
    {
        OutputSet outputs;
        writeFileAtomic(outputs.stage(face), std::string("new face"));
        writeFileAtomic(outputs.stage(report), std::string("new report"));
        outputs.commit();
    }
    CHECK(readFile(face) == "new face");
    CHECK(readFile(report) == "new report");
    CHECK(fileCount(dir) == 2);
    fs::remove_all(dir);
}

TEST_CASE("an output naming an input, a second output or a missing folder is refused before any work",
          "[core][outputs]") {
    const fs::path dir = freshFolder("likeness_output_set_refusals");
    const std::string skull = (dir / "skull.ply").string();
    writeFileAtomic(skull, std::string("skull"));
    OutputSet outputs({skull, ""});
    CHECK_THROWS_WITH(outputs.stage((dir / "." / "skull.ply").string()), Catch::Contains("is also an input"));
    fs::create_hard_link(skull, dir / "linked.ply");
    CHECK_THROWS_WITH(outputs.stage((dir / "linked.ply").string()), Catch::Contains("is also an input"));
    outputs.stage((dir / "face.ply").string());
    CHECK_THROWS_WITH(outputs.stage((dir / "face.ply").string()), Catch::Contains("named twice"));
    CHECK_THROWS_WITH(outputs.stage("/nonexistent/r.json"), Catch::Contains("the folder /nonexistent does not exist"));
    CHECK_THROWS_WITH(outputs.stage(dir.string()), Catch::Contains("is a folder"));
    CHECK(readFile(skull) == "skull");
    fs::remove_all(dir);
}

TEST_CASE("temporaries of a run that was killed are removed by the next; a live run's are kept", "[core][outputs]") {
    const fs::path dir = freshFolder("likeness_output_set_stale");
    const std::string face = (dir / "face.ply").string();
    // pid 0 is never a process of ours: its temporaries are leftovers.
    std::ofstream(dir / "face.tmp-0-12345.ply") << "left by a killed run";
    std::ofstream(dir / "face.tmp-0-1.tmp-0-2.ply") << "left by a killed run's atomic save";
    const std::string live = (dir / ("face.tmp-" + std::to_string(::getpid()) + "-7.ply")).string();
    std::ofstream(live) << "being written by a running process";
    std::ofstream(dir / "face.tmp-notes.ply") << "not a temporary name";
    CHECK(removeStaleTemporaries(face) == 2);
    CHECK(fs::exists(live));
    CHECK(fs::exists(dir / "face.tmp-notes.ply"));
    fs::remove_all(dir);
}

TEST_CASE("SIGTERM removes the temporaries before the process ends", "[core][outputs]") {
    const fs::path dir = freshFolder("likeness_output_set_signal");
    const std::string face = (dir / "face.ply").string();
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        std::signal(SIGTERM, SIG_DFL);  // the test runner's own handler would otherwise keep ours out
        OutputSet outputs;
        std::ofstream(outputs.stage(face)) << "half a face";
        std::raise(SIGTERM);
        ::_exit(0);  // not reached
    }
    int status = 0;
    REQUIRE(::waitpid(child, &status, 0) == child);
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == SIGTERM);
    CHECK(fileCount(dir) == 0);
    fs::remove_all(dir);
}
