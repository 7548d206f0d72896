// Saved boards on SQLite.
#include "service/common/clock.h"
#include "service/store/sqlite_store.h"

namespace snowdem::service {
namespace {

constexpr const char* kBoardColumns = "id, name, board_json, created_at";

BoardRow read_board(const Statement& st) {
    return {st.int64(0), st.text(1), st.text(2), st.real(3)};
}

}  // namespace

std::optional<BoardRow> SqliteStore::save_board(const NewBoard& board) {
    const double now = unix_now_s();
    auto st = db_.prepare(
        "INSERT INTO boards (name, board_json, created_at) VALUES (?1, ?2, ?3) ON CONFLICT (name) DO NOTHING "
        "RETURNING id");
    st.bind(1, board.name).bind(2, board.board_json).bind(3, now);
    if (!st.step()) return std::nullopt;  // the name is taken
    return BoardRow{st.int64(0), board.name, board.board_json, now};
}

std::optional<BoardRow> SqliteStore::get_board(std::int64_t id) {
    auto st = db_.prepare(std::string("SELECT ") + kBoardColumns + " FROM boards WHERE id = ?1");
    st.bind(1, id);
    if (!st.step()) return std::nullopt;
    return read_board(st);
}

BoardPage SqliteStore::list_boards(const BoardQuery& q) {
    auto st = db_.prepare(std::string("SELECT ") + kBoardColumns +
                          " FROM boards WHERE (?1 IS NULL OR instr(lower(name), lower(?1)) > 0) "
                          "ORDER BY lower(name), id LIMIT ?2 OFFSET ?3");
    st.bind(1, q.name_contains).bind(2, q.limit + 1).bind(3, q.offset);
    BoardPage page;
    while (st.step()) page.boards.push_back(read_board(st));
    if (static_cast<int>(page.boards.size()) > q.limit) {
        page.boards.resize(static_cast<std::size_t>(q.limit));
        page.next_offset = q.offset + q.limit;
    }
    return page;
}

BoardReplaced SqliteStore::replace_board(std::int64_t id, const NewBoard& board) {
    Transaction tx(db_);
    {
        auto taken = db_.prepare("SELECT 1 FROM boards WHERE name = ?1 AND id <> ?2");
        taken.bind(1, board.name).bind(2, id);
        if (taken.step()) return {BoardReplaced::Kind::name_taken, {}};
    }
    double created_at = 0;
    {
        auto st = db_.prepare("UPDATE boards SET name = ?2, board_json = ?3 WHERE id = ?1 RETURNING created_at");
        st.bind(1, id).bind(2, board.name).bind(3, board.board_json);
        if (!st.step()) return {BoardReplaced::Kind::no_such_board, {}};
        created_at = st.real(0);
    }
    tx.commit();
    return {BoardReplaced::Kind::replaced, {id, board.name, board.board_json, created_at}};
}

bool SqliteStore::delete_board(std::int64_t id) {
    auto st = db_.prepare("DELETE FROM boards WHERE id = ?1");
    st.bind(1, id);
    st.run();
    return db_.changes() > 0;
}

}  // namespace snowdem::service
