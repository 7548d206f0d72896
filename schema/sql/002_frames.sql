-- Rendered frames of a run: PNG bytes kept in the store, written in
-- the same transaction that marks the run succeeded, so a frame is never seen
-- without its run and a re-run never leaves orphans. Frame n is at t = n * interval.
CREATE TABLE frames (
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  n      INTEGER NOT NULL CHECK (n >= 0),
  t_s    REAL NOT NULL,
  png    BLOB NOT NULL,
  PRIMARY KEY (run_id, n)
) WITHOUT ROWID;

-- Artefacts of a run other than frames (board.stl, animation.gif, ...), by name.
CREATE TABLE run_files (
  run_id       INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  name         TEXT NOT NULL,
  content_type TEXT NOT NULL,
  data         BLOB NOT NULL,
  PRIMARY KEY (run_id, name)
) WITHOUT ROWID;
