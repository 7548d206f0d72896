// A flexible board's outputs through the API, from a real run: the time
// series' bend and twist as the worker recorded them (not the zeros of a
// store that drops them), the pressure profile as JSON, CSV and the study's
// chart, and the STL of the board as bent at the last frame beside the
// unbent one.
#include "server_fixture.h"

#include <cmath>
#include <cstring>
#include <sstream>

namespace snowdem::test {
namespace {

using nlohmann::json;

class FlexOutputsTest : public ServerTest {};

// The column of `name` in a {"columns", "rows"} answer.
std::vector<double> column(const json& table, const std::string& name) {
    const auto& columns = table["columns"];
    const auto at = std::find(columns.begin(), columns.end(), name);
    EXPECT_NE(at, columns.end()) << name;
    std::vector<double> out;
    if (at == columns.end()) return out;
    const auto k = static_cast<std::size_t>(at - columns.begin());
    for (const auto& row : table["rows"]) out.push_back(row[k].is_null() ? NAN : row[k].get<double>());
    return out;
}

TEST_F(FlexOutputsTest, FlexibleRunServesBendTwistProfileAndBentStl) {
    start_server(1);
    json body = tiny_study(1, 0.1);
    body["boards"][0]["flex"] = {{"flexible", true}};
    body["run"]["steering_end_s"] = 0.05;  // the profile's window inside the short run
    auto res = post_json("/v1/studies", body);
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202) << res->body;
    const json accepted = json::parse(res->body);
    const long study = accepted["id"], id = accepted["run_ids"][0];
    ASSERT_TRUE(wait_run(id, "succeeded"));
    const std::string run = "/v1/runs/" + std::to_string(id);

    // the board settles under the rider's 60 kg at the bindings: it bends,
    // by far less than its length
    const json series = get_json(run + "/timeseries");
    const std::vector<double> bend = column(series, "bend_m"), twist = column(series, "twist_deg");
    ASSERT_FALSE(bend.empty());
    double largest_bend_m = 0;
    for (std::size_t i = 0; i < bend.size(); ++i) {
        ASSERT_TRUE(std::isfinite(bend[i]) && std::isfinite(twist[i])) << "sample " << i;
        largest_bend_m = std::max(largest_bend_m, std::abs(bend[i]));
    }
    EXPECT_GT(largest_bend_m, 1e-5);
    EXPECT_LT(largest_bend_m, 0.05);
    EXPECT_EQ(bend.front(), 0.0);  // at rest, undeformed, at t = 0

    const json profile = get_json(run + "/pressure_profile");
    ASSERT_EQ(profile["x_m"].size(), 30u);
    ASSERT_EQ(profile["base_N_m"].size(), 30u);
    ASSERT_EQ(profile["edge_N_m"].size(), 30u);
    EXPECT_GT(profile["samples"].get<int>(), 0);
    double force_N = 0;  // the profile's integral: the snow carries board and rider
    const double bin_m = profile["x_m"][1].get<double>() - profile["x_m"][0].get<double>();
    for (std::size_t k = 0; k < 30; ++k)
        force_N += (profile["base_N_m"][k].get<double>() + profile["edge_N_m"][k].get<double>()) * bin_m;
    EXPECT_GT(force_N, 0.0);
    const json view = get_json(run);
    EXPECT_EQ(view["links"]["pressure_profile"], run + "/pressure_profile");

    auto csv = http().Get((run + "/pressure_profile").c_str(), {{"Accept", "text/csv"}});
    ASSERT_TRUE(csv);
    ASSERT_EQ(csv->status, 200);
    std::istringstream lines(csv->body);
    std::string header, line;
    std::getline(lines, header);
    EXPECT_EQ(header, "x_m,base_N_m,edge_N_m,total_N_m");
    int rows = 0;
    while (std::getline(lines, line)) ++rows;
    EXPECT_EQ(rows, 30);

    auto chart = http().Get(("/v1/studies/" + std::to_string(study) + "/charts/pressure_profile.png").c_str());
    ASSERT_TRUE(chart);
    ASSERT_EQ(chart->status, 200) << chart->body;
    EXPECT_EQ(chart->get_header_value("Content-Type"), "image/png");
    EXPECT_EQ(chart->body.substr(1, 3), "PNG");

    auto flat = http().Get((run + "/board.stl").c_str());
    auto bent = http().Get((run + "/board_bent.stl").c_str());
    ASSERT_TRUE(flat && bent);
    ASSERT_EQ(flat->status, 200);
    ASSERT_EQ(bent->status, 200) << bent->body;
    EXPECT_EQ(bent->get_header_value("Content-Type"), "model/stl");
    ASSERT_EQ(bent->body.size(), flat->body.size());  // the same mesh, moved
    EXPECT_NE(bent->body.substr(84), flat->body.substr(84));
}

TEST_F(FlexOutputsTest, RigidRunHasNoBentStlZeroBendAndNoProfileChartBeforeItsWindow) {
    start_server(1);
    auto res = post_json("/v1/studies", tiny_study(1, 0.05));  // ends before run.steering_end_s (0.4 s)
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202) << res->body;
    const json accepted = json::parse(res->body);
    const long study = accepted["id"], id = accepted["run_ids"][0];
    ASSERT_TRUE(wait_run(id, "succeeded"));
    const std::string run = "/v1/runs/" + std::to_string(id);
    for (double b : column(get_json(run + "/timeseries"), "bend_m")) EXPECT_EQ(b, 0.0);
    auto bent = http().Get((run + "/board_bent.stl").c_str());
    ASSERT_TRUE(bent);
    EXPECT_EQ(bent->status, 404);
    EXPECT_EQ(get_json(run + "/pressure_profile")["samples"], 0);
    auto chart = http().Get(("/v1/studies/" + std::to_string(study) + "/charts/pressure_profile.png").c_str());
    ASSERT_TRUE(chart);
    EXPECT_EQ(chart->status, 409);
}

}  // namespace
}  // namespace snowdem::test
