#pragma once
// What a finished run leaves in the store: its record (samples, averages,
// summary) and its rendered frames, written and read as SQL rows.
#include "service/store/sqlite.h"
#include "solver/run_record.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace snowdem::service {

/// One rendered frame: frame n is at t = n * frame_interval_s.
struct Frame {
    int n = 0;
    double t_s = 0;   ///< (s)
    std::string png;  ///< PNG bytes
};

/// A named artefact of a run other than frames (board.stl, animation.gif).
struct RunFile {
    std::string name, content_type, data;
};

struct RunResults {
    solver::RunRecord record;
    std::vector<Frame> frames;
    std::vector<RunFile> files;
};

/// Inserts every row of `results` for run `run_id`, replacing rows of an earlier
/// attempt. Call inside the transaction that marks the run succeeded.
void write_results(Db& db, std::int64_t run_id, const RunResults& results);

/// The record back from its rows (samples, averages, summary); nothing when the
/// run has no summary (not succeeded).
std::optional<solver::RunRecord> read_record(Db& db, std::int64_t run_id, bool with_samples = true);
std::optional<solver::RunSummary> read_summary(Db& db, std::int64_t run_id);

struct FrameInfo {
    int n = 0;
    double t_s = 0;
    std::int64_t bytes = 0;
};
std::vector<FrameInfo> list_frames(Db& db, std::int64_t run_id);
std::optional<std::string> read_frame(Db& db, std::int64_t run_id, std::int64_t n);
std::optional<RunFile> read_run_file(Db& db, std::int64_t run_id, const std::string& name);

}  // namespace snowdem::service
