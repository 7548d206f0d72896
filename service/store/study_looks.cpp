#include "service/store/study_looks.h"

#include "service/common/clock.h"
#include "service/store/run_result_rows.h"
#include "schema/scenario_codec.h"
#include "solver/snow_bed.h"
#include "solver/study_comparison.h"

#include <nlohmann/json.hpp>

namespace snowdem::service {

std::vector<NewRun> runs_for_beds(const solver::Study& study, int first_bed, int last_bed,
                                  const std::string& request_json) {
    std::vector<NewRun> runs;
    for (std::size_t b = 0; b < study.boards.size(); ++b) {
        const std::string scenario = schema::encode_study(solver::one_board_study(study, study.boards[b])).dump();
        for (int k = first_bed; k < last_bed; ++k) {
            NewRun r;
            r.board_index = static_cast<int>(b);
            r.bed_index = k;
            r.board_name = study.boards[b].name;
            r.bed_key = solver::bed_key(study.snow, study.bed, study.bed.seed + static_cast<std::uint64_t>(k));
            r.request_json = request_json.empty() ? schema::encode_board(study.boards[b]).dump() : request_json;
            r.scenario_json = scenario;
            runs.push_back(std::move(r));
        }
    }
    return runs;
}

std::vector<std::int64_t> insert_runs(Db& db, std::optional<std::int64_t> study_id, const std::vector<NewRun>& runs,
                                      int max_attempts, double now) {
    auto ins = db.prepare(
        "INSERT INTO runs (study_id, board_index, bed_index, board_name, bed_key, request_json, scenario_json, "
        "max_attempts, created_at) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)");
    std::vector<std::int64_t> ids;
    for (const NewRun& r : runs) {
        if (study_id) ins.bind(1, *study_id); else ins.bind_null(1);
        ins.bind(2, r.board_index).bind(3, r.bed_index).bind(4, r.board_name).bind(5, r.bed_key);
        ins.bind(6, r.request_json).bind(7, r.scenario_json).bind(8, max_attempts).bind(9, now);
        ins.run();
        ins.reset();
        ids.push_back(db.last_insert_rowid());
    }
    return ids;
}

std::optional<NextLook> plan_next_look(const std::string& scenario_json, int beds,
                                       const std::vector<solver::RunRecord>& records) {
    const auto decoded = schema::decode_study(nlohmann::json::parse(scenario_json));
    if (!decoded.ok()) return std::nullopt;
    const solver::Study& study = *decoded.value;
    if (!solver::until_resolved(study)) return std::nullopt;  // a fixed study
    const int next = solver::next_bed_count(study, beds, solver::compare_boards(study, records));
    if (next <= beds) return std::nullopt;
    return NextLook{next, runs_for_beds(study, beds, next)};
}

int add_next_look(Db& db, std::int64_t study_id, int max_attempts) {
    std::string scenario_json;
    int beds = 0;
    {
        auto st = db.prepare("SELECT scenario_json, bed_count FROM studies WHERE id = ?1");
        st.bind(1, study_id);
        if (!st.step()) return 0;
        scenario_json = st.text(0);
        beds = static_cast<int>(st.int64(1));
    }
    std::vector<solver::RunRecord> records;
    {
        auto st = db.prepare("SELECT id, status FROM runs WHERE study_id = ?1");
        st.bind(1, study_id);
        std::vector<std::int64_t> succeeded;
        while (st.step()) {
            if (st.text(1) != "succeeded") return 0;  // the look is not over (or a run failed: stop adding)
            succeeded.push_back(st.int64(0));
        }
        for (std::int64_t id : succeeded)
            if (auto r = read_record(db, id, /*with_samples=*/false)) records.push_back(std::move(*r));
    }
    const auto look = plan_next_look(scenario_json, beds, records);
    if (!look) return 0;
    insert_runs(db, study_id, look->runs, max_attempts, unix_now_s());
    auto up = db.prepare("UPDATE studies SET bed_count = ?2 WHERE id = ?1");
    up.bind(1, study_id).bind(2, look->bed_count);
    up.run();
    return static_cast<int>(look->runs.size());
}

}  // namespace snowdem::service
