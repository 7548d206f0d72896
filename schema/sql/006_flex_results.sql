-- A flexible board's outputs: its bend and twist in every sample (0 on a
-- rigid board; NULL in rows stored before they were kept), and every run's
-- pressure profile, the contacts' normal force along the board's length
-- averaged over the summary's window, a row a length bin.
ALTER TABLE samples ADD COLUMN bend_m REAL;     -- centre deflection from the contact points' chord (+: centre up)
ALTER TABLE samples ADD COLUMN twist_rad REAL;  -- nose contact point's twist against the tail's

CREATE TABLE pressure_profiles (
  run_id   INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  bin      INTEGER NOT NULL,                    -- from 0 at the tail
  x_m      REAL NOT NULL,                       -- the bin's centre, body frame
  base_N_m REAL,                                -- the base's normal force per length
  edge_N_m REAL,                                -- the edges' and rims'
  samples  INTEGER NOT NULL,                    -- samples averaged, the same in every bin
  PRIMARY KEY (run_id, bin)
) WITHOUT ROWID;
