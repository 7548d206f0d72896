-- A flexible board's outputs: its bend and twist in every sample (0 on a
-- rigid board; NULL in rows stored before they were kept), and every run's
-- pressure profile, the contacts' normal force along the board's length
-- averaged over the summary's window, a row a length bin.
ALTER TABLE samples ADD COLUMN bend_m double precision;     -- centre deflection from the contact points' chord (+: centre up)
ALTER TABLE samples ADD COLUMN twist_rad double precision;  -- nose contact point's twist against the tail's

CREATE TABLE pressure_profiles (
  run_id   bigint NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  bin      integer NOT NULL,                    -- from 0 at the tail
  x_m      double precision NOT NULL,           -- the bin's centre, body frame
  base_N_m double precision,                    -- the base's normal force per length
  edge_N_m double precision,                    -- the edges' and rims'
  samples  integer NOT NULL,                    -- samples averaged, the same in every bin
  PRIMARY KEY (run_id, bin)
);
