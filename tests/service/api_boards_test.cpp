// Saved boards over HTTP (POST, GET, PUT, DELETE /v1/boards), and the study
// list sorted by a metric.
#include "server_fixture.h"

namespace snowdem::test {
namespace {

using nlohmann::json;

class BoardsApi : public ServerTest {
protected:
    int status_of(const httplib::Result& res) { return res ? res->status : -1; }
    json problem_of(const httplib::Result& res) { return res ? json::parse(res->body) : json(); }
    httplib::Result put_json(const std::string& path, const json& body, const httplib::Headers& h = {}) {
        return http().Put(path.c_str(), h, body.dump(), "application/json");
    }
};

TEST_F(BoardsApi, SaveReadListAndDeleteABoard) {
    start_server(0);
    const json board = {{"name", "R10"}, {"sidecut_radius_m", 10}, {"length_m", 1.55}};
    auto saved = post_json("/v1/boards", board);
    ASSERT_TRUE(saved);
    ASSERT_EQ(saved->status, 201) << saved->body;
    const json view = json::parse(saved->body);
    const long id = view["id"].get<long>();
    EXPECT_EQ(saved->get_header_value("Location"), "/v1/boards/" + std::to_string(id));
    EXPECT_EQ(view["name"], "R10");
    EXPECT_EQ(view["board"], board);  // as sent: no default filled in
    EXPECT_EQ(get_json("/v1/boards/" + std::to_string(id))["board"], board);
    ASSERT_EQ(status_of(post_json("/v1/boards", {{"name", "Alpha"}})), 201);
    const json list = get_json("/v1/boards");
    ASSERT_EQ(list["boards"].size(), 2u);
    EXPECT_EQ(list["boards"][0]["name"], "Alpha");  // by name
    EXPECT_EQ(list["boards"][1]["name"], "R10");
    EXPECT_TRUE(list["next_page_token"].is_null());
    const json named = get_json("/v1/boards?name=r1");
    ASSERT_EQ(named["boards"].size(), 1u);
    EXPECT_EQ(named["boards"][0]["id"], id);
    ASSERT_EQ(status_of(http().Delete(("/v1/boards/" + std::to_string(id)).c_str())), 204);
    EXPECT_EQ(status_of(http().Get(("/v1/boards/" + std::to_string(id)).c_str())), 404);
    EXPECT_EQ(status_of(http().Delete(("/v1/boards/" + std::to_string(id)).c_str())), 404);
    EXPECT_EQ(get_json("/v1/boards")["boards"].size(), 1u);
}

TEST_F(BoardsApi, RefusesABadFieldANamelessBoardAndATakenName) {
    start_server(0);
    auto bad = post_json("/v1/boards", {{"name", "long"}, {"length_m", 9}});
    ASSERT_EQ(status_of(bad), 422);
    const json errors = problem_of(bad)["errors"];
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0]["pointer"], "/length_m");  // relative to the board sent, as the page's fields are
    auto nameless = post_json("/v1/boards", {{"sidecut_radius_m", 10}});
    ASSERT_EQ(status_of(nameless), 422);
    EXPECT_EQ(problem_of(nameless)["errors"][0]["pointer"], "/name");
    auto unknown = post_json("/v1/boards", {{"name", "x"}, {"colour", "red"}});
    ASSERT_EQ(status_of(unknown), 422);
    EXPECT_EQ(problem_of(unknown)["errors"][0]["pointer"], "/colour");
    ASSERT_EQ(status_of(post_json("/v1/boards", {{"name", "R5"}, {"sidecut_radius_m", 5}})), 201);
    auto taken = post_json("/v1/boards", {{"name", "R5"}, {"sidecut_radius_m", 6}});
    ASSERT_EQ(status_of(taken), 409);
    EXPECT_EQ(problem_of(taken)["errors"][0]["pointer"], "/name");
    EXPECT_EQ(get_json("/v1/boards")["boards"][0]["board"]["sidecut_radius_m"], 5);  // the first one stays
    EXPECT_EQ(status_of(http().Post("/v1/boards", "{", "application/json")), 400);
    EXPECT_EQ(status_of(http().Post("/v1/boards", "{}", "text/plain")), 415);
    EXPECT_EQ(status_of(http().Get("/v1/boards?sort=name")), 400);
}

TEST_F(BoardsApi, PutOverwritesOrRenamesABoardInPlaceAndRefusesAnotherBoardsName) {
    start_server(0);
    auto first = post_json("/v1/boards", {{"name", "R10"}, {"sidecut_radius_m", 10}});
    ASSERT_EQ(status_of(first), 201);
    const json saved = json::parse(first->body);
    const std::string self = "/v1/boards/" + std::to_string(saved["id"].get<long>());
    ASSERT_EQ(status_of(post_json("/v1/boards", {{"name", "R5"}, {"sidecut_radius_m", 5}})), 201);
    // overwritten under its own name
    auto over = put_json(self, {{"name", "R10"}, {"sidecut_radius_m", 11}});
    ASSERT_EQ(status_of(over), 200) << over->body;
    EXPECT_EQ(json::parse(over->body)["board"]["sidecut_radius_m"], 11);
    EXPECT_EQ(json::parse(over->body)["id"], saved["id"]);
    EXPECT_EQ(json::parse(over->body)["created_at"], saved["created_at"]);
    // renamed: the same id, the old name free for another board
    const json renamed_board = {{"name", "R11"}, {"sidecut_radius_m", 11}};
    auto renamed = put_json(self, renamed_board);
    ASSERT_EQ(status_of(renamed), 200);
    EXPECT_EQ(get_json(self)["name"], "R11");
    EXPECT_EQ(get_json(self)["board"], renamed_board);
    EXPECT_TRUE(get_json("/v1/boards?name=R10")["boards"].empty());
    EXPECT_EQ(status_of(post_json("/v1/boards", {{"name", "R11"}})), 409);
    EXPECT_EQ(status_of(post_json("/v1/boards", {{"name", "R10"}})), 201);
    // another saved board's name: 409 beside the name, as POST answers; nothing changed
    auto taken = put_json(self, {{"name", "R5"}});
    ASSERT_EQ(status_of(taken), 409);
    EXPECT_EQ(problem_of(taken)["type"], problem_of(post_json("/v1/boards", {{"name", "R5"}}))["type"]);
    EXPECT_EQ(problem_of(taken)["errors"][0]["pointer"], "/name");
    EXPECT_EQ(get_json(self)["board"], renamed_board);
    // checked as POST checks
    auto bad = put_json(self, {{"name", "R11"}, {"length_m", 9}});
    ASSERT_EQ(status_of(bad), 422);
    EXPECT_EQ(problem_of(bad)["errors"][0]["pointer"], "/length_m");
    EXPECT_EQ(problem_of(put_json(self, {{"sidecut_radius_m", 9}}))["errors"][0]["pointer"], "/name");
    EXPECT_EQ(status_of(http().Put(self.c_str(), "{", "application/json")), 400);
    EXPECT_EQ(status_of(put_json("/v1/boards/999", {{"name", "R99"}})), 404);
    EXPECT_EQ(status_of(put_json("/v1/boards/x", {{"name", "R99"}})), 404);
    EXPECT_EQ(get_json(self)["board"], renamed_board);
}

TEST_F(BoardsApi, SavingAndDeletingNeedTheTokenReadingDoesNot) {
    auto options = test_serve_options(db(), 0);
    options.token = "s3cret-token";
    start_server(options);
    const httplib::Headers auth = {{"Authorization", "Bearer s3cret-token"}};
    EXPECT_EQ(status_of(post_json("/v1/boards", {{"name", "R10"}})), 401);
    ASSERT_EQ(status_of(post_json("/v1/boards", {{"name", "R10"}}, auth)), 201);
    EXPECT_EQ(status_of(http().Get("/v1/boards/1")), 200);
    EXPECT_EQ(status_of(http().Put("/v1/boards/1", R"({"name":"R9"})", "application/json")), 401);
    EXPECT_EQ(status_of(http().Put("/v1/boards/1", auth, R"({"name":"R9"})", "application/json")), 200);
    EXPECT_EQ(status_of(http().Delete("/v1/boards/1")), 401);
    EXPECT_EQ(status_of(http().Delete("/v1/boards/1", auth)), 204);
}

TEST_F(BoardsApi, ListPagesWithATokenBoundToItsName) {
    start_server(0);
    for (const char* name : {"c", "a", "b"}) ASSERT_EQ(status_of(post_json("/v1/boards", {{"name", name}})), 201);
    const json first = get_json("/v1/boards?page_size=2");
    ASSERT_EQ(first["boards"].size(), 2u);
    EXPECT_EQ(first["boards"][1]["name"], "b");
    ASSERT_TRUE(first["next_page_token"].is_string());
    const std::string token = first["next_page_token"].get<std::string>();
    const json rest = get_json("/v1/boards?page_size=2&page_token=" + token);
    ASSERT_EQ(rest["boards"].size(), 1u);
    EXPECT_EQ(rest["boards"][0]["name"], "c");
    EXPECT_EQ(status_of(http().Get(("/v1/boards?name=a&page_token=" + token).c_str())), 400);
    // a study list's token is not a board list's
    ASSERT_EQ(status_of(post_json("/v1/studies", tiny_study())), 202);
    ASSERT_EQ(status_of(post_json("/v1/studies", tiny_study())), 202);
    const json studies = get_json("/v1/studies?page_size=1");
    ASSERT_TRUE(studies["next_page_token"].is_string());
    EXPECT_EQ(status_of(http().Get(("/v1/boards?page_token=" + studies["next_page_token"].get<std::string>()).c_str())), 400);
}

TEST_F(BoardsApi, StudyListSortsByAMetricAndListsItsMean) {
    start_server(0);
    ASSERT_EQ(status_of(post_json("/v1/studies", tiny_study())), 202);
    const json page = get_json("/v1/studies?sort=-mean_attack_angle_deg");
    ASSERT_EQ(page["studies"].size(), 1u);
    EXPECT_EQ(page["studies"][0]["metric"], (json{{"name", "mean_attack_angle_deg"}, {"mean", nullptr}}));  // no result yet
    EXPECT_FALSE(get_json("/v1/studies")["studies"][0].contains("metric"));
    auto bad = http().Get("/v1/studies?sort=-colour");
    ASSERT_EQ(status_of(bad), 400);
    EXPECT_NE(problem_of(bad)["detail"].get<std::string>().find("-final_lateral_m"), std::string::npos);
}

}  // namespace
}  // namespace snowdem::test
