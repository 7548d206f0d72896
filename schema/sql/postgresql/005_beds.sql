-- Settled snow beds shared by every worker of the store, by bed key: built
-- once cluster-wide (the builder holds an advisory lock on the key), then
-- loaded by any worker. SQLite stores keep beds in each host's --bed-cache.

CREATE TABLE beds (
  bed_key    text PRIMARY KEY,          -- solver::bed_key of the bed's parameters and seed
  checkpoint bytea NOT NULL,            -- solver::save_bed's file, as it is
  size_bytes bigint NOT NULL,
  built_by   text NOT NULL,             -- the worker that built it
  built_at   double precision NOT NULL  -- unix s
);

-- The builder of a bed now, with its last sign of life: a waiter gives up on a
-- builder silent too long (stopped, hung) and builds the bed itself.
CREATE TABLE bed_builds (
  bed_key    text PRIMARY KEY,
  builder    text NOT NULL,
  touched_at double precision NOT NULL  -- unix s, the server's clock
);
