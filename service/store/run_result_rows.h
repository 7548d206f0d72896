#pragma once
// What a finished run leaves in the store: its record (samples, averages,
// summary) and its rendered frames, written and read as SQL rows.
#include "service/store/run_results.h"
#include "service/store/sqlite.h"
#include "solver/run_record.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace snowdem::service {

/// Inserts every row of `results` for run `run_id`, replacing rows of an earlier
/// attempt. Call inside the transaction that marks the run succeeded.
void write_results(Db& db, std::int64_t run_id, const RunResults& results);

/// The record back from its rows (samples, averages, summary); nothing when the
/// run has no summary (not succeeded).
std::optional<solver::RunRecord> read_record(Db& db, std::int64_t run_id, bool with_samples = true);
std::optional<solver::RunSummary> read_summary(Db& db, std::int64_t run_id);

std::vector<FrameInfo> list_frames(Db& db, std::int64_t run_id);
std::optional<std::string> read_frame(Db& db, std::int64_t run_id, std::int64_t n);
std::optional<RunFile> read_run_file(Db& db, std::int64_t run_id, const std::string& name);

}  // namespace snowdem::service
