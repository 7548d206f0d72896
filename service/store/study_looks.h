#pragma once
// A study's runs look by look: the runs of a range of beds, and the beds a
// study run until resolved adds when its last run of a look succeeds.
#include "service/store/sqlite.h"
#include "service/store/store_types.h"
#include "solver/run_record.h"
#include "solver/scenario.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace snowdem::service {

/// Every board's run on beds [first_bed, last_bed), board-major. A study's
/// runs carry their board as the request; `request_json` (a single run's
/// whole body) replaces it when not empty.
std::vector<NewRun> runs_for_beds(const solver::Study& study, int first_bed, int last_bed,
                                  const std::string& request_json = "");

/// Inserts `runs` (queued) for study `study_id` (nullopt: single runs);
/// returns their ids. Call inside the caller's transaction.
std::vector<std::int64_t> insert_runs(Db& db, std::optional<std::int64_t> study_id, const std::vector<NewRun>& runs,
                                      int max_attempts, double now);

/// The runs a study's next look adds, and the study's bed count after it.
struct NextLook {
    int bed_count = 0;
    std::vector<NewRun> runs;
};

/// What a study run until resolved does once every run of its look has
/// succeeded (`records` their results, `beds` its bed count now): nothing when
/// the study is fixed, decided, or at its last look. Engine-independent.
std::optional<NextLook> plan_next_look(const std::string& scenario_json, int beds,
                                       const std::vector<solver::RunRecord>& records);

/// Inside the transaction that marked a run of study `study_id` succeeded:
/// when that was the look's last run and the study compares until resolved,
/// enqueues the next look's runs (max_attempts each) and records the study's
/// new bed count. Returns the runs added (0: none).
int add_next_look(Db& db, std::int64_t study_id, int max_attempts);

}  // namespace snowdem::service
