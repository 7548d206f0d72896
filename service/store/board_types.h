#pragma once
// Saved boards as plain structs: a board design kept by name, apart from any study.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace snowdem::service {

/// One saved board.
struct BoardRow {
    std::int64_t id = 0;
    std::string name;        ///< unique among saved boards
    std::string board_json;  ///< the board object as sent (canonical JSON)
    double created_at = 0;   ///< unix s
};

/// A board to save.
struct NewBoard {
    std::string name, board_json;
};

/// What renaming and overwriting a saved board came to.
struct BoardReplaced {
    enum class Kind { replaced, no_such_board, name_taken } kind = Kind::replaced;
    BoardRow board;  ///< replaced: the row as it is now
};

/// Filter and position of one page of GET /v1/boards (ordered by name).
struct BoardQuery {
    std::optional<std::string> name_contains;  ///< case-insensitive substring of the name
    std::int64_t offset = 0;                   ///< boards skipped in this order
    int limit = 20;
};

struct BoardPage {
    std::vector<BoardRow> boards;
    std::optional<std::int64_t> next_offset;  ///< set when more rows follow
};

}  // namespace snowdem::service
