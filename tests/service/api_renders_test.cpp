// Renders of a finished run through the API: the frame list matches
// duration / interval, frames are PNGs of the listed length, the board's STL
// and the study's charts download, and bad frame numbers are refused.
#include "server_fixture.h"

#include <cstring>

namespace snowdem::test {
namespace {

using nlohmann::json;

class RendersTest : public ServerTest {};

TEST_F(RendersTest, FinishedRunServesItsFramesStlAndStudyCharts) {
    start_server(1);
    auto res = post_json("/v1/studies", tiny_study(1, 0.1));
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 202) << res->body;
    const json accepted = json::parse(res->body);
    const long study = accepted["id"];
    const long id = accepted["run_ids"][0];
    ASSERT_TRUE(wait_run(id, "succeeded"));
    const std::string run = "/v1/runs/" + std::to_string(id);

    // 0.1 s at the default 0.05 s interval: frames at t = 0, 0.05, 0.1, each on
    // the time step nearest its time (within a millisecond here)
    const json list = get_json(run + "/frames");
    ASSERT_EQ(list["frames"].size(), 3u) << list.dump(2);
    for (std::size_t n = 0; n < 3; ++n) {
        EXPECT_EQ(list["frames"][n]["n"], n);
        EXPECT_NEAR(list["frames"][n]["t_s"].get<double>(), 0.05 * n, 1e-3);
    }
    auto png = http().Get((run + "/frames/1.png").c_str());
    ASSERT_TRUE(png);
    ASSERT_EQ(png->status, 200);
    EXPECT_EQ(png->get_header_value("Content-Type"), "image/png");
    EXPECT_EQ(static_cast<long>(png->body.size()), list["frames"][1]["bytes"].get<long>());
    EXPECT_EQ(png->body.substr(1, 3), "PNG");

    for (const char* bad : {"/frames/3.png", "/frames/01.png", "/frames/-1.png", "/frames/99999999999999999999.png",
                            "/frames/..%2f0.png", "/frames/x.png"}) {
        auto r = http().Get((run + bad).c_str());
        ASSERT_TRUE(r) << bad;
        EXPECT_TRUE(r->status == 404 || r->status == 400) << bad << " -> " << r->status;
    }

    auto stl = http().Get((run + "/board.stl").c_str());
    ASSERT_TRUE(stl);
    ASSERT_EQ(stl->status, 200);
    EXPECT_EQ(stl->get_header_value("Content-Type"), "model/stl");
    // binary STL: 80-byte header, triangle count, 50 bytes a triangle
    ASSERT_GT(stl->body.size(), 84u);
    std::uint32_t triangles = 0;
    std::memcpy(&triangles, stl->body.data() + 80, 4);
    EXPECT_GT(triangles, 100u);
    EXPECT_EQ(stl->body.size(), 84u + 50u * triangles);

    auto chart = http().Get(("/v1/studies/" + std::to_string(study) + "/charts/trajectory.png").c_str());
    ASSERT_TRUE(chart);
    ASSERT_EQ(chart->status, 200) << chart->body;
    EXPECT_EQ(chart->get_header_value("Content-Type"), "image/png");
    EXPECT_GT(chart->body.size(), 10000u);
    auto unknown = http().Get(("/v1/studies/" + std::to_string(study) + "/charts/pie.png").c_str());
    ASSERT_TRUE(unknown);
    EXPECT_EQ(unknown->status, 404);
}

}  // namespace
}  // namespace snowdem::test
