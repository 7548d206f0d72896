// Saved boards on PostgreSQL.
#include "service/common/clock.h"
#include "service/store/pg_params.h"
#include "service/store/pg_transact.h"

namespace snowdem::service {
namespace {

constexpr const char* kBoardColumns = "id, name, board_json, created_at";

BoardRow read_board(const pqxx::row& row) {
    return {row[0].as<std::int64_t>(), row[1].as<std::string>(), row[2].as<std::string>(), row[3].as<double>()};
}

}  // namespace

std::optional<BoardRow> PgStore::save_board(const NewBoard& board) {
    return transact([&](pqxx::work& tx) -> std::optional<BoardRow> {
        const double now = unix_now_s();
        PgParams p;
        p.add(board.name).add(board.board_json).add(now);
        const auto r = p.exec(tx, "INSERT INTO boards (name, board_json, created_at) VALUES ($1, $2, $3) "
                                  "ON CONFLICT (name) DO NOTHING RETURNING id");
        if (r.empty()) return std::nullopt;  // the name is taken
        return BoardRow{r[0][0].as<std::int64_t>(), board.name, board.board_json, now};
    });
}

std::optional<BoardRow> PgStore::get_board(std::int64_t id) {
    return transact([&](pqxx::work& tx) -> std::optional<BoardRow> {
        const auto r = tx.exec_params(std::string("SELECT ") + kBoardColumns + " FROM boards WHERE id = $1", id);
        if (r.empty()) return std::nullopt;
        return read_board(r[0]);
    });
}

BoardPage PgStore::list_boards(const BoardQuery& q) {
    return transact([&](pqxx::work& tx) {
        PgParams p;
        p.add(q.name_contains).add(q.limit + 1).add(q.offset);
        // names in byte order whatever the server's locale, as SQLite orders them
        const auto r = p.exec(tx, std::string("SELECT ") + kBoardColumns +
                                      " FROM boards WHERE ($1::text IS NULL OR strpos(lower(name), lower($1)) > 0) "
                                      "ORDER BY lower(name) COLLATE \"C\", id LIMIT $2 OFFSET $3");
        BoardPage page;
        for (const auto& row : r) page.boards.push_back(read_board(row));
        if (static_cast<int>(page.boards.size()) > q.limit) {
            page.boards.resize(static_cast<std::size_t>(q.limit));
            page.next_offset = q.offset + q.limit;
        }
        return page;
    });
}

BoardReplaced PgStore::replace_board(std::int64_t id, const NewBoard& board) {
    try {
        return transact([&](pqxx::work& tx) -> BoardReplaced {
            PgParams other;
            other.add(id).add(board.name);
            if (!other.exec(tx, "SELECT 1 FROM boards WHERE name = $2 AND id <> $1").empty())
                return {BoardReplaced::Kind::name_taken, {}};
            PgParams p;
            p.add(id).add(board.name).add(board.board_json);
            const auto r = p.exec(tx, "UPDATE boards SET name = $2, board_json = $3 WHERE id = $1 RETURNING created_at");
            if (r.empty()) return {BoardReplaced::Kind::no_such_board, {}};
            return {BoardReplaced::Kind::replaced, {id, board.name, board.board_json, r[0][0].as<double>()}};
        });
    } catch (const pqxx::unique_violation&) {
        return {BoardReplaced::Kind::name_taken, {}};  // another connection took the name meanwhile
    }
}

bool PgStore::delete_board(std::int64_t id) {
    return transact([&](pqxx::work& tx) {
        return tx.exec_params("DELETE FROM boards WHERE id = $1", id).affected_rows() > 0;
    });
}

}  // namespace snowdem::service
