// The `snowdem` command line as a user meets it, on the real binary: help for
// the program and for each command, the version, exit 2 with the usage line
// on bad input, and `validate` on good and bad studies.
#include "test_support.h"

#include "schema/scenario_codec.h"
#include "solver/version.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace snowdem::test {
namespace {

/// The line of `help` that lists `option` ("  --threads N ..."); "" when none does.
std::string help_line(const std::string& help, const std::string& option) {
    std::istringstream in(help);
    for (std::string line; std::getline(in, line);)
        if (line.rfind("  " + option + " ", 0) == 0 || line == "  " + option) return line;
    return "";
}

struct CommandOptions {
    std::string command;
    std::vector<std::string> valued;  ///< options that take a value: each states its default or "required"
    std::vector<std::string> flags;
};

// The options of each command, by the name scripts and the README use.
const std::vector<CommandOptions> kCommands = {
    {"run", {"--out", "--threads", "--jobs", "--bed-cache", "--frame-interval", "--vtk-every"}, {"--frames", "--top-view"}},
    {"validate", {}, {}},
    {"bench",
     {"--particles", "--steps", "--threads", "--skin", "--bed-cache", "--pair-precision"},
     {"--unstreamed"}},
    {"serve",
     {"--listen", "--workers", "--max-queued", "--max-particles", "--max-duration-s", "--max-attempts",
      "--http-threads", "--db", "--bed-cache", "--lease-s", "--renew-s", "--poll-s", "--threads",
      "--frame-interval-s", "--retention-days", "--retention-count"},
     {}},
    {"worker",
     {"--id", "--db", "--bed-cache", "--lease-s", "--renew-s", "--poll-s", "--threads", "--frame-interval-s"},
     {}},
};

std::vector<std::string> example_studies() {
    std::vector<std::string> paths;
    for (const auto& e : std::filesystem::directory_iterator(std::string(SNOWDEM_SOURCE_DIR) + "/schema/examples"))
        if (e.path().extension() == ".json") paths.push_back(e.path().string());
    return paths;
}

std::string number_text(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

TEST(Cli, TopLevelHelpListsEveryCommandAndExitsZero) {
    const Finished r = run_snowdem({"--help"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("Usage: snowdem"), std::string::npos) << r.out;
    EXPECT_NE(help_line(r.out, "--version"), "") << r.out;
    for (const auto& c : kCommands) EXPECT_NE(help_line(r.out, c.command), "") << c.command << " in\n" << r.out;
}

TEST(Cli, EveryCommandsHelpListsEachOptionWithItsDefaultAndExitsZero) {
    for (const auto& c : kCommands) {
        const Finished r = run_snowdem({c.command, "--help"});
        ASSERT_EQ(r.exit_code, 0) << c.command << ": " << r.err;
        EXPECT_EQ(r.err, "") << c.command;
        EXPECT_NE(r.out.find("Usage: snowdem " + c.command), std::string::npos) << r.out;
        for (const auto& o : c.valued) {
            const std::string line = help_line(r.out, o);
            ASSERT_NE(line, "") << c.command << " " << o << " missing from\n" << r.out;
            EXPECT_TRUE(line.find("default: ") != std::string::npos || line.find("[required]") != std::string::npos)
                << c.command << ": " << line;
        }
        for (const auto& f : c.flags) EXPECT_NE(help_line(r.out, f), "") << c.command << " " << f << "\n" << r.out;
    }
}

TEST(Cli, HelpStatesTheDefaultsTheServiceUses) {
    const service::ServeOptions serve;
    const service::WorkerOptions worker;
    const Finished s = run_snowdem({"serve", "--help"});
    ASSERT_EQ(s.exit_code, 0) << s.err;
    EXPECT_NE(help_line(s.out, "--listen").find("default: " + serve.host + ":" + std::to_string(serve.port)),
              std::string::npos);
    EXPECT_NE(help_line(s.out, "--db").find("default: " + serve.db_path), std::string::npos);
    EXPECT_NE(help_line(s.out, "--max-queued").find("default: " + std::to_string(serve.limits.max_queued)),
              std::string::npos);
    EXPECT_NE(help_line(s.out, "--max-particles").find("default: " + std::to_string(serve.limits.max_particles)),
              std::string::npos);
    EXPECT_NE(help_line(s.out, "--max-duration-s").find("default: " + number_text(serve.limits.max_duration_s)),
              std::string::npos);
    EXPECT_NE(help_line(s.out, "--http-threads").find("default: " + std::to_string(serve.http_threads)),
              std::string::npos);
    EXPECT_NE(help_line(s.out, "--lease-s").find("default: " + number_text(worker.lease_s)), std::string::npos);
    EXPECT_NE(help_line(s.out, "--poll-s").find("default: " + number_text(worker.poll_interval_s)),
              std::string::npos);
    // units: every option in seconds says so
    for (const std::string o : {"--max-duration-s", "--lease-s", "--renew-s", "--poll-s", "--frame-interval-s"})
        EXPECT_NE(help_line(s.out, o).find("(s)"), std::string::npos) << help_line(s.out, o);
}

TEST(Cli, VersionPrintsTheCodesVersionAndExitsZero) {
    const Finished r = run_snowdem({"--version"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // the version CMake gives the binary is the one every summary records
    EXPECT_EQ(r.out, std::string("snowdem ") + snowdem::kVersion + "\n");
}

TEST(Cli, UnknownOptionExitsTwoWithTheUsageLineOnStderr) {
    const TempDir dir;
    const std::string study = example_studies().front();
    const std::vector<std::vector<std::string>> lines = {
        {"run", study, "--out", dir.file("out"), "--no-such-option"},
        {"validate", study, "--no-such-option"},
        {"bench", "--no-such-option"},
        {"serve", "--no-such-option"},
        {"worker", "--no-such-option"},
    };
    for (const auto& args : lines) {
        const Finished r = run_snowdem(args);
        EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.err;
        EXPECT_EQ(r.out, "") << args[0];
        EXPECT_NE(r.err.find("--no-such-option"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("Usage: snowdem " + args[0]), std::string::npos) << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(dir.file("out")));  // nothing ran
}

TEST(Cli, UnknownCommandOrNoneExitsTwoWithTheUsageLine) {
    for (const std::vector<std::string>& args : {std::vector<std::string>{"frobnicate"}, std::vector<std::string>{}}) {
        const Finished r = run_snowdem(args);
        EXPECT_EQ(r.exit_code, 2) << r.err;
        EXPECT_NE(r.err.find("Usage: snowdem [OPTIONS] COMMAND"), std::string::npos) << r.err;
    }
}

TEST(Cli, ValueOutOfRangeExitsTwoNamingTheOption) {
    const Finished threads = run_snowdem({"bench", "--threads", "0"});
    EXPECT_EQ(threads.exit_code, 2);
    EXPECT_NE(threads.err.find("--threads: 0 is not in 1 to 256"), std::string::npos) << threads.err;
    const Finished nan = run_snowdem({"worker", "--poll-s", "nan"});
    EXPECT_EQ(nan.exit_code, 2);
    EXPECT_NE(nan.err.find("--poll-s"), std::string::npos) << nan.err;
    const Finished renew = run_snowdem({"worker", "--lease-s", "1", "--renew-s", "2"});
    EXPECT_EQ(renew.exit_code, 2);
    EXPECT_NE(renew.err.find("--renew-s"), std::string::npos) << renew.err;
}

TEST(Cli, ValidateAcceptsEveryExampleAndCountsItsRuns) {
    const auto examples = example_studies();
    ASSERT_FALSE(examples.empty());
    for (const auto& path : examples) {
        std::ifstream in(path);
        const auto decoded = schema::decode_study_text(std::string(std::istreambuf_iterator<char>(in), {}));
        ASSERT_TRUE(decoded.ok()) << path;
        const Finished r = run_snowdem({"validate", path});
        EXPECT_EQ(r.exit_code, 0) << path << ": " << r.err;
        const std::string expected = "valid: " + std::to_string(decoded.value->boards.size()) + " boards x " +
                                     std::to_string(decoded.value->bed_count) + " beds, ";
        EXPECT_EQ(r.out.rfind(expected, 0), 0u) << r.out;
        EXPECT_NE(r.out.find("'" + decoded.value->name + "'"), std::string::npos) << r.out;
        if (!decoded.value->sweep.field.empty())  // sweep_edge_angle.json
            EXPECT_NE(r.out.find("\nsweep: " + decoded.value->sweep.field + " over " +
                                 std::to_string(decoded.value->sweep.values.size()) + " values"),
                      std::string::npos) << r.out;
    }
}

TEST(Cli, ValidateRejectsAnInvalidStudyNamingEachFieldAndExitsOne) {
    const TempDir dir;
    {
        std::ofstream out(dir.file("bad.json"));
        out << R"({"bed_count": 0, "boards": [{"sidecut_radius_m": -3}]})";
    }
    const Finished r = run_snowdem({"validate", dir.file("bad.json")});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("/bed_count: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("/boards/0/sidecut_radius_m: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(2 errors)"), std::string::npos) << r.err;
}

TEST(Cli, ValidateOfAMissingFileExitsTwo) {
    const TempDir dir;
    const Finished r = run_snowdem({"validate", dir.file("none.json")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("Usage: snowdem validate"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace snowdem::test
