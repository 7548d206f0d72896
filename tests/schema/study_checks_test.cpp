// The study's cross-field rules (solver::check), reported at the JSON pointer
// of the field they name.
#include "schema/scenario_codec.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace snowdem::schema {
namespace {

using nlohmann::json;
using namespace test;  // the suite's helpers: test_support.h

TEST(ScenarioCodec, CrossFieldRulesOfSolverCheckPointAtTheField) {
    const auto errors = errors_of(json::parse(R"({"boards": [
        {"name": "long_edge", "effective_edge_m": 1.6, "length_m": 1.5},
        {"name": "ok"},
        {"name": "deep", "sidecut_radius_m": 1.2, "width_m": 0.3}]})"));
    const FieldError* edge = error_at(errors, "/boards/0/effective_edge_m");
    ASSERT_NE(edge, nullptr) << listed(errors);
    EXPECT_NE(edge->message.find("1.6"), std::string::npos) << edge->message;
    const FieldError* deep = error_at(errors, "/boards/2/sidecut_radius_m");
    ASSERT_NE(deep, nullptr) << listed(errors);
    EXPECT_NE(deep->message.find("sidecut deeper than half the width"), std::string::npos) << deep->message;
    EXPECT_EQ(errors.size(), 2u) << listed(errors);
}

TEST(ScenarioCodec, StartBeyondTheBedIsAnError) {
    json doc = one_board();
    doc["bed"]["length_m"] = 2.0;
    doc["run"]["start_from_uphill_m"] = 3.0;
    const auto errors = errors_of(doc);
    ASSERT_NE(error_at(errors, "/run/start_from_uphill_m"), nullptr) << listed(errors);
}

TEST(ScenarioCodec, TorqueEndingBeforeItStartsIsAnError) {
    json doc = one_board();
    doc["run"]["torques"] = json::array({{{"start_s", 0.5}, {"end_s", 0.2}, {"torque_Nm", {0, 0, 1}}}});
    const auto errors = errors_of(doc);
    ASSERT_NE(error_at(errors, "/run/torques/0"), nullptr) << listed(errors);
    // an omitted end_s means "to the end of the run"
    doc["run"]["torques"][0].erase("end_s");
    const auto d = decode_study(doc);
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    EXPECT_TRUE(std::isinf(d.value->run.torques[0].end_s));
}

}  // namespace
}  // namespace snowdem::schema
