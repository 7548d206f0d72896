-- snowdem store, version 1: studies, runs (the job queue), attempts, results.
-- Times are unix seconds (REAL). Angles in radians, SI units named in columns.

CREATE TABLE studies (
  id            INTEGER PRIMARY KEY AUTOINCREMENT,
  name          TEXT NOT NULL,
  request_json  TEXT NOT NULL,          -- the body as received (canonical JSON)
  scenario_json TEXT NOT NULL,          -- the resolved study (encode_study)
  bed_count     INTEGER NOT NULL,
  created_at    REAL NOT NULL
);

-- One run = one board on one bed. The queue is this table.
CREATE TABLE runs (
  id               INTEGER PRIMARY KEY AUTOINCREMENT,
  study_id         INTEGER REFERENCES studies(id),   -- NULL for POST /v1/runs
  board_index      INTEGER NOT NULL,
  bed_index        INTEGER NOT NULL,
  board_name       TEXT NOT NULL,
  bed_key          TEXT NOT NULL,
  request_json     TEXT NOT NULL,
  scenario_json    TEXT NOT NULL,       -- resolved study holding exactly this board
  status           TEXT NOT NULL DEFAULT 'queued'
                   CHECK (status IN ('queued', 'running', 'succeeded', 'failed', 'cancelled')),
  progress         REAL NOT NULL DEFAULT 0 CHECK (progress BETWEEN 0 AND 1),
  phase            TEXT,
  attempts         INTEGER NOT NULL DEFAULT 0,   -- claims that started (a graceful release gives one back)
  max_attempts     INTEGER NOT NULL,
  cancel_requested INTEGER NOT NULL DEFAULT 0,
  lease_owner      TEXT,
  lease_expires_at REAL,
  created_at       REAL NOT NULL,
  started_at       REAL,
  finished_at      REAL,
  error            TEXT
);
CREATE INDEX runs_by_status ON runs(status, id);
CREATE INDEX runs_by_study ON runs(study_id, id);
CREATE INDEX runs_by_lease ON runs(lease_expires_at) WHERE status = 'running';

-- Every claim of a run, for auditing (a job is never run by two workers at once).
CREATE TABLE attempts (
  run_id     INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  attempt    INTEGER NOT NULL,
  worker     TEXT NOT NULL,
  started_at REAL NOT NULL,
  ended_at   REAL,
  outcome    TEXT,                      -- succeeded, failed, cancelled, released, lease_expired
  PRIMARY KEY (run_id, attempt, started_at)
);

-- One row per output step of a succeeded run (global frame unless board frame).
CREATE TABLE samples (
  run_id           INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  step             INTEGER NOT NULL,
  t_s              REAL NOT NULL,
  x_m REAL, y_m REAL, z_m REAL,
  vx_m_s REAL, vy_m_s REAL, vz_m_s REAL,
  qw REAL, qx REAL, qy REAL, qz REAL,
  roll_rad REAL, pitch_rad REAL, yaw_rad REAL,
  wx_rad_s REAL, wy_rad_s REAL, wz_rad_s REAL,
  force_X_N REAL, force_Y_N REAL, force_Z_N REAL,          -- snow force, global
  force_bx_N REAL, force_by_N REAL, force_bz_N REAL,       -- snow force, board frame
  torque_X_Nm REAL, torque_Y_Nm REAL, torque_Z_Nm REAL,    -- snow torque about the centre, global
  attack_angle_rad REAL, edge_angle_rad REAL,
  contacts INTEGER,
  PRIMARY KEY (run_id, step)
) WITHOUT ROWID;

-- 0.1 s bin averages.
CREATE TABLE averages (
  run_id     INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  bin        INTEGER NOT NULL,
  t_start_s  REAL NOT NULL, t_end_s REAL NOT NULL,
  force_X_N REAL, force_Y_N REAL, force_Z_N REAL,
  force_bx_N REAL, force_by_N REAL, force_bz_N REAL,
  attack_angle_rad REAL, edge_angle_rad REAL,
  y_m REAL,
  samples INTEGER,
  PRIMARY KEY (run_id, bin)
) WITHOUT ROWID;

CREATE TABLE summaries (
  run_id                INTEGER PRIMARY KEY REFERENCES runs(id) ON DELETE CASCADE,
  final_lateral_m       REAL,
  max_lateral_m         REAL,
  max_abs_force_Y_N     REAL,
  mean_attack_angle_rad REAL,
  mean_edge_angle_rad   REAL,
  sink_m                REAL,
  turn_radius_m         REAL,           -- NULL when the path is straight
  skid                  INTEGER,
  left_slope            INTEGER,
  left_slope_t_s        REAL,
  steps                 INTEGER,
  particles             INTEGER,
  wall_s                REAL,
  particle_steps_per_s  REAL,
  seed                  INTEGER,
  version               TEXT
);

-- Idempotency-Key of POST /v1/runs and POST /v1/studies: the same key and body
-- answers the stored response again.
CREATE TABLE idempotency_keys (
  key           TEXT PRIMARY KEY,
  route         TEXT NOT NULL,
  request_json  TEXT NOT NULL,
  status        INTEGER NOT NULL,
  response_json TEXT NOT NULL,
  location      TEXT,
  created_at    REAL NOT NULL
);

-- Worker processes and threads seen recently (for /readyz and /metrics).
CREATE TABLE workers (
  name         TEXT PRIMARY KEY,
  pid          INTEGER,
  started_at   REAL NOT NULL,
  last_seen_at REAL NOT NULL
);
