-- Boards saved by name, to start a design from (POST /v1/boards): the board
-- object as it was sent, in the schema's form (canonical JSON), defaults left out.
CREATE TABLE boards (
  id         INTEGER PRIMARY KEY AUTOINCREMENT,
  name       TEXT NOT NULL UNIQUE,
  board_json TEXT NOT NULL,
  created_at REAL NOT NULL              -- unix s
);
