#pragma once
// The files of a study run by the CLI: DIR/summary.json, DIR/<board>/timeseries.csv,
// averages.csv and pressure_profile.csv (per bed under DIR/<board>/bed-<k>/ when K > 1, the first
// bed's also at DIR/<board>/). summary.json is rewritten after every board.
#include "solver/run_record.h"
#include "solver/scenario.h"

#include <string>
#include <vector>

namespace snowdem::service {

class StudyFiles {
public:
    StudyFiles(std::string directory, const solver::Study& study);
    /// Directory of one board on bed k (created).
    std::string run_directory(const std::string& board, int bed_index) const;
    /// Writes the run's CSVs and rewrites summary.json.
    void add(solver::RunRecord run);
    /// Records a failure in summary.json.
    void fail(const std::string& error);
    /// Final summary.json with the study's wall time.
    void finish(double wall_s);
    const std::vector<solver::RunRecord>& runs() const { return runs_; }

private:
    void write_summary(const std::string& status, const std::string& error, double wall_s) const;
    std::string directory_;
    solver::Study study_;
    std::vector<solver::RunRecord> runs_;
};

/// Writes text to path atomically (temp file + rename).
void write_text_file(const std::string& path, const std::string& text);

}  // namespace snowdem::service
