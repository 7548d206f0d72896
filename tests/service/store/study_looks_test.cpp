// A study run until resolved, on each backend: the look's last run to
// succeed enqueues the next look's runs, in the same transaction.
#include "service/store/study_looks.h"
#include "store_backend.h"
#include "schema/scenario_codec.h"
#include "solver/snow_bed.h"

#include <gtest/gtest.h>

#include <functional>
#include <map>

namespace snowdem::test {
namespace {

using service::Store;
using StudyLooksOn = StoreBackend;

solver::Study two_boards(int max_bed_count) {
    auto d = schema::decode_study(nlohmann::json::parse(R"({"bed_count": 2, "boards": [{"name": "a"}, {"name": "b"}]})"));
    EXPECT_TRUE(d.ok());
    d.value->compare.max_bed_count = max_bed_count;
    d.value->compare.bed_step = 2;
    return *d.value;
}

TEST(RunsForBeds, EachRunOfASweepHoldsAStudyOfItsOneBoardThatDecodes) {
    // the sweep's values name one board each: a run's study of one board must not carry them
    const auto d = schema::decode_study(nlohmann::json::parse(
        R"({"bed_count": 2, "sweep": {"field": "sidecut_radius_m", "values": [6, 12], "board": {"name": "S"}}})"));
    ASSERT_TRUE(d.ok());
    const auto runs = service::runs_for_beds(*d.value, 0, 2);
    ASSERT_EQ(runs.size(), 4u);
    for (const auto& r : runs) {
        const auto one = schema::decode_study(nlohmann::json::parse(r.scenario_json));
        ASSERT_TRUE(one.ok()) << r.board_name << ": " << schema::format_errors(one.errors);
        ASSERT_EQ(one.value->boards.size(), 1u);
        EXPECT_EQ(one.value->boards[0].name, r.board_name);
    }
    EXPECT_EQ(runs[0].board_name, runs[1].board_name);  // board-major: both beds of the first value
    EXPECT_NE(runs[0].board_name, runs[2].board_name);
}

TEST(RunsForBeds, EachRunOfARunSweepHoldsItsValueOnTheBedsOfTheUnsweptStudy) {
    // the worker runs the scenario a run holds: its run must carry the board's value, its beds the study's
    const auto d = schema::decode_study(nlohmann::json::parse(
        R"({"bed_count": 2, "sweep": {"field": "run.initial_speed_m_s", "values": [0.5, 2], "board": {"name": "v"}}})"));
    ASSERT_TRUE(d.ok()) << schema::format_errors(d.errors);
    const auto plain = schema::decode_study(nlohmann::json::parse(R"({"bed_count": 2, "boards": [{"name": "v"}]})"));
    ASSERT_TRUE(plain.ok());
    const auto runs = service::runs_for_beds(*d.value, 0, 2);
    const auto plain_runs = service::runs_for_beds(*plain.value, 0, 2);
    ASSERT_EQ(runs.size(), 4u);
    const std::map<std::string, double> speed_of = {{"v0.5", 0.5}, {"v2", 2.0}};
    for (const auto& r : runs) {
        const auto one = schema::decode_study(nlohmann::json::parse(r.scenario_json));
        ASSERT_TRUE(one.ok()) << r.board_name << ": " << schema::format_errors(one.errors);
        ASSERT_EQ(speed_of.count(r.board_name), 1u) << r.board_name;
        EXPECT_EQ(one.value->run.initial_speed_m_s, speed_of.at(r.board_name)) << r.board_name;
        EXPECT_TRUE(one.value->sweep.field.empty());
        EXPECT_EQ(r.bed_key, plain_runs[static_cast<std::size_t>(r.bed_index)].bed_key) << r.board_name;
    }
    EXPECT_NE(runs[0].bed_key, runs[1].bed_key);  // two beds, each shared by both values
}

TEST(RunsForBeds, EachRunOfAStudyWithComparedPairsHoldsAStudyThatDecodes) {
    // the pairs name the study's other boards: a run's study of one board must not carry them
    const auto d = schema::decode_study(nlohmann::json::parse(
        R"({"bed_count": 2, "compare": {"pairs": [{"a": "B", "b": "A"}]}, "boards": [{"name": "A"}, {"name": "B"}]})"));
    ASSERT_TRUE(d.ok()) << schema::format_errors(d.errors);
    const auto runs = service::runs_for_beds(*d.value, 0, 2);
    ASSERT_EQ(runs.size(), 4u);
    for (const auto& r : runs) {
        const auto one = schema::decode_study(nlohmann::json::parse(r.scenario_json));
        ASSERT_TRUE(one.ok()) << r.board_name << ": " << schema::format_errors(one.errors);
        EXPECT_TRUE(one.value->compare.pairs.empty());
    }
}

void submit(Store& store, const solver::Study& study) {
    service::Submission s;
    s.route = "POST /v1/studies";
    s.request_json = "{}";
    s.study = service::NewStudy{study.name, "{}", schema::encode_study(study).dump(), study.bed_count};
    s.runs = service::runs_for_beds(study, 0, study.bed_count);
    s.respond = [](std::int64_t, const std::vector<std::int64_t>&) { return service::StoredResponse{}; };
    store.submit(s);
}

/// Claims and succeeds every queued run, its final Y from `final_y(board, bed)`.
int run_all(Store& store, const std::function<double(const std::string&, int)>& final_y) {
    Store& q = store;
    int n = 0;
    while (auto job = q.claim("w", 60)) {
        service::RunResults r;
        r.record.board_name = job->board_name;
        r.record.bed_index = job->bed_index;
        r.record.summary.final_lateral_m = final_y(job->board_name, job->bed_index);
        r.record.summary.max_abs_force_Y_N = 50;
        r.record.summary.turn_radius_m = std::numeric_limits<double>::infinity();
        EXPECT_TRUE(q.succeed(*job, "w", r));
        ++n;
    }
    return n;
}

// noise larger than the difference: unresolved at every look
double noisy(const std::string& board, int bed) { return 0.30 + (board == "b" ? 0.001 : 0.0) + 0.05 * ((bed * 7 + board[0]) % 5); }

TEST_P(StudyLooksOn, AnUnresolvedLookEnqueuesTheNextUntilTheLastLook) {
    Store& store = StoreBackend::store();
    submit(store, two_boards(6));
    EXPECT_EQ(run_all(store, noisy), 12);  // looks of 2, 4 and 6 beds, two boards each
    const auto runs = store.study_runs(1);
    ASSERT_EQ(runs.size(), 12u);
    EXPECT_EQ(runs.back().bed_index, 5);
    EXPECT_EQ(store.get_study(1)->bed_count, 6);
}

TEST_P(StudyLooksOn, ADecidedLookAddsNothing) {
    Store& store = StoreBackend::store();
    submit(store, two_boards(6));
    // b turns 5 cm more on every bed, 1 mm of spread: greater at the first look
    EXPECT_EQ(run_all(store, [](const std::string& b, int bed) { return b == "b" ? 0.35 + 0.001 * bed : 0.30; }), 4);
    EXPECT_EQ(store.study_runs(1).size(), 4u);
    EXPECT_EQ(store.get_study(1)->bed_count, 2);
}

TEST_P(StudyLooksOn, AFixedStudyAddsNothing) {
    Store& store = StoreBackend::store();
    submit(store, two_boards(0));
    EXPECT_EQ(run_all(store, noisy), 4);
    EXPECT_EQ(store.get_study(1)->bed_count, 2);
}

TEST(StudyLooks, RunsForBedsAreBoardMajorWithTheirBedKeys) {
    const solver::Study s = two_boards(6);
    const auto runs = service::runs_for_beds(s, 2, 4);
    ASSERT_EQ(runs.size(), 4u);
    EXPECT_EQ(runs[0].board_name, "a");
    EXPECT_EQ(runs[0].bed_index, 2);
    EXPECT_EQ(runs[1].bed_index, 3);
    EXPECT_EQ(runs[2].board_name, "b");
    EXPECT_EQ(runs[0].bed_key, solver::bed_key(s.snow, s.bed, s.bed.seed + 2));
    EXPECT_NE(runs[0].bed_key, runs[1].bed_key);
}

INSTANTIATE_TEST_SUITE_P(Backends, StudyLooksOn, ::testing::ValuesIn(test_backends()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace snowdem::test
