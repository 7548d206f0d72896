// Saved boards on each backend: a name saved once, read back as sent, listed
// by name and paged, overwritten and renamed, deleted.
#include "store_backend.h"

#include <gtest/gtest.h>

namespace snowdem::test {
namespace {

using Boards = StoreBackend;

std::vector<std::string> names_of(const service::BoardPage& p) {
    std::vector<std::string> names;
    for (const auto& b : p.boards) names.push_back(b.name);
    return names;
}

TEST_P(Boards, SavedBoardReadsBackAsSentAndItsNameIsTakenOnce) {
    auto& st = store();
    const std::string json = R"({"length_m":1.55,"name":"R10","sidecut_radius_m":10})";
    const auto saved = st.save_board({"R10", json});
    ASSERT_TRUE(saved);
    EXPECT_GT(saved->id, 0);
    EXPECT_GT(saved->created_at, 0);
    const auto read = st.get_board(saved->id);
    ASSERT_TRUE(read);
    EXPECT_EQ(read->name, "R10");
    EXPECT_EQ(read->board_json, json);
    EXPECT_DOUBLE_EQ(read->created_at, saved->created_at);
    EXPECT_FALSE(st.save_board({"R10", "{}"}));  // the name is taken: the first board stays
    EXPECT_EQ(st.get_board(saved->id)->board_json, json);
    EXPECT_EQ(count("boards"), 1);
    EXPECT_FALSE(st.get_board(saved->id + 1));
}

TEST_P(Boards, ListIsByNameInAnyCaseFilteredAndPaged) {
    auto& st = store();
    for (const char* name : {"beta", "Alpha", "gamma", "alpha-2", "Delta"}) ASSERT_TRUE(st.save_board({name, "{}"}));
    service::BoardQuery q;
    EXPECT_EQ(names_of(st.list_boards(q)), (std::vector<std::string>{"Alpha", "alpha-2", "beta", "Delta", "gamma"}));
    q.name_contains = "ALPHA";
    EXPECT_EQ(names_of(st.list_boards(q)), (std::vector<std::string>{"Alpha", "alpha-2"}));
    q = {};
    q.limit = 2;
    std::vector<std::string> seen;
    for (int page = 0; page < 5; ++page) {
        const auto p = st.list_boards(q);
        for (const auto& b : p.boards) seen.push_back(b.name);
        if (!p.next_offset) break;
        q.offset = *p.next_offset;
    }
    EXPECT_EQ(seen, (std::vector<std::string>{"Alpha", "alpha-2", "beta", "Delta", "gamma"}));
}

TEST_P(Boards, ReplaceOverwritesAndRenamesInPlaceAndRefusesAnotherBoardsName) {
    auto& st = store();
    const auto a = st.save_board({"a", R"({"name":"a"})"});
    const auto b = st.save_board({"b", R"({"name":"b"})"});
    ASSERT_TRUE(a && b);
    using Kind = service::BoardReplaced::Kind;
    // overwritten under its own name: not a conflict with itself
    auto out = st.replace_board(a->id, {"a", R"({"name":"a","sidecut_radius_m":11})"});
    ASSERT_EQ(out.kind, Kind::replaced);
    EXPECT_EQ(out.board.id, a->id);
    EXPECT_EQ(out.board.board_json, R"({"name":"a","sidecut_radius_m":11})");
    EXPECT_DOUBLE_EQ(out.board.created_at, a->created_at);
    // renamed: the same id under the new name, the old name free
    out = st.replace_board(a->id, {"a2", R"({"name":"a2"})"});
    ASSERT_EQ(out.kind, Kind::replaced);
    const auto read = st.get_board(a->id);
    ASSERT_TRUE(read);
    EXPECT_EQ(read->name, "a2");
    EXPECT_EQ(read->board_json, R"({"name":"a2"})");
    EXPECT_DOUBLE_EQ(read->created_at, a->created_at);
    EXPECT_EQ(names_of(st.list_boards({})), (std::vector<std::string>{"a2", "b"}));
    // another board's name: refused, nothing changed
    EXPECT_EQ(st.replace_board(a->id, {"b", "{}"}).kind, Kind::name_taken);
    EXPECT_EQ(st.get_board(a->id)->name, "a2");
    EXPECT_EQ(st.get_board(b->id)->board_json, R"({"name":"b"})");
    EXPECT_EQ(st.replace_board(b->id + 100, {"c", "{}"}).kind, Kind::no_such_board);
    EXPECT_EQ(count("boards"), 2);
    EXPECT_TRUE(st.save_board({"a", "{}"}));
    EXPECT_FALSE(st.save_board({"a2", "{}"}));
}

TEST_P(Boards, DeleteRemovesTheBoardAndFreesItsName) {
    auto& st = store();
    const auto a = st.save_board({"a", "{}"});
    const auto b = st.save_board({"b", "{}"});
    ASSERT_TRUE(a && b);
    EXPECT_TRUE(st.delete_board(a->id));
    EXPECT_FALSE(st.get_board(a->id));
    EXPECT_FALSE(st.delete_board(a->id));
    EXPECT_TRUE(st.get_board(b->id));
    EXPECT_TRUE(st.save_board({"a", "{\"name\":\"a\"}"}));
}

INSTANTIATE_TEST_SUITE_P(Backends, Boards, ::testing::ValuesIn(test_backends()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace snowdem::test
