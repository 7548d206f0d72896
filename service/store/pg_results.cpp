// A run's results on PostgreSQL: samples, averages and the pressure profile
// as multi-row INSERTs (numbers only, written as literals), the summary,
// frames and files as parameters (bytea sent binary).
#include "service/store/pg_params.h"
#include "service/store/pg_transact.h"
#include "service/store/result_columns.h"

#include <limits>

namespace snowdem::service {
namespace {

/// Rows per INSERT of samples or averages.
constexpr std::size_t kRowsPerInsert = 500;

void literal(std::string& sql, double v) {
    const auto text = pg_real_text(v);
    sql += text ? *text : "NULL";
}

void literal3(std::string& sql, const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) {
        sql += ", ";
        literal(sql, v[i]);
    }
}

void sample_values(std::string& sql, std::int64_t run_id, std::size_t k, const solver::Sample& s) {
    sql += "(" + std::to_string(run_id) + ", " + std::to_string(k) + ", ";
    literal(sql, s.t_s);
    literal3(sql, s.position_m);
    literal3(sql, s.velocity_m_s);
    for (double q : {s.attitude.w(), s.attitude.x(), s.attitude.y(), s.attitude.z()}) {
        sql += ", ";
        literal(sql, q);
    }
    literal3(sql, s.roll_pitch_yaw_rad);
    literal3(sql, s.angular_velocity_rad_s);
    literal3(sql, s.snow_force_N);
    literal3(sql, s.snow_force_board_N);
    literal3(sql, s.snow_torque_Nm);
    sql += ", ";
    literal(sql, s.attack_angle_rad);
    sql += ", ";
    literal(sql, s.edge_angle_rad);
    sql += ", " + std::to_string(s.contacts);
    for (double v : {s.bend_m, s.twist_rad}) {
        sql += ", ";
        literal(sql, v);
    }
    sql += ")";
}

void average_values(std::string& sql, std::int64_t run_id, std::size_t k, const solver::AverageBin& b) {
    sql += "(" + std::to_string(run_id) + ", " + std::to_string(k) + ", ";
    literal(sql, b.t_start_s);
    sql += ", ";
    literal(sql, b.t_end_s);
    literal3(sql, b.snow_force_N);
    literal3(sql, b.snow_force_board_N);
    for (double v : {b.attack_angle_rad, b.edge_angle_rad, b.y_m}) {
        sql += ", ";
        literal(sql, v);
    }
    sql += ", " + std::to_string(b.samples) + ")";
}

// One bin of a pressure profile (the profile's three columns at k).
struct ProfileBin {
    const solver::PressureProfile* profile;
    std::size_t k;
};

void profile_values(std::string& sql, std::int64_t run_id, std::size_t k, const ProfileBin& b) {
    sql += "(" + std::to_string(run_id) + ", " + std::to_string(k);
    for (double v : {b.profile->x_m[b.k], b.profile->base_N_m[b.k], b.profile->edge_N_m[b.k]}) {
        sql += ", ";
        literal(sql, v);
    }
    sql += ", " + std::to_string(b.profile->samples) + ")";
}

template <class Row, class Values>
void insert_rows(pqxx::transaction_base& tx, const std::string& head, std::int64_t run_id, const std::vector<Row>& rows,
                 Values values) {
    for (std::size_t first = 0; first < rows.size(); first += kRowsPerInsert) {
        std::string sql = head;
        for (std::size_t k = first; k < std::min(rows.size(), first + kRowsPerInsert); ++k) {
            if (k > first) sql += ", ";
            values(sql, run_id, k, rows[k]);
        }
        tx.exec(sql);
    }
}

Eigen::Vector3d read3(const pqxx::row& row, int col) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {pg_real_or(row, col, nan), pg_real_or(row, col + 1, nan), pg_real_or(row, col + 2, nan)};
}

}  // namespace

void pg_write_results(pqxx::transaction_base& tx, std::int64_t run_id, const RunResults& results) {
    for (const char* table : {"samples", "averages", "summaries", "pressure_profiles", "frames", "run_files"})
        tx.exec_params(std::string("DELETE FROM ") + table + " WHERE run_id = $1", run_id);
    insert_rows(tx, std::string("INSERT INTO samples (run_id, step, ") + kSampleColumns + ") VALUES ", run_id,
                results.record.samples, sample_values);
    insert_rows(tx, std::string("INSERT INTO averages (run_id, bin, ") + kAverageColumns + ") VALUES ", run_id,
                results.record.averages, average_values);
    std::vector<ProfileBin> bins;
    for (std::size_t k = 0; k < results.record.pressure.x_m.size(); ++k) bins.push_back({&results.record.pressure, k});
    insert_rows(tx, std::string("INSERT INTO pressure_profiles (run_id, ") + kProfileColumns + ") VALUES ", run_id, bins,
                profile_values);
    const solver::RunSummary& s = results.record.summary;
    PgParams p;
    p.add(run_id).add(s.final_lateral_m).add(s.max_lateral_m).add(s.max_abs_force_Y_N).add(s.mean_attack_angle_rad);
    p.add(s.mean_edge_angle_rad).add(s.sink_m).add(s.turn_radius_m).add(s.skid ? 1 : 0).add(s.left_slope ? 1 : 0);
    p.add(s.left_slope_t_s).add(static_cast<std::int64_t>(s.steps)).add(static_cast<std::int64_t>(s.particles));
    p.add(s.wall_s).add(s.particle_steps_per_s).add(static_cast<std::int64_t>(s.seed)).add(s.version);
    std::string placeholders;
    for (int i = 2; i <= kSummaryValues + 1; ++i) placeholders += ", $" + std::to_string(i);
    p.exec(tx, std::string("INSERT INTO summaries (run_id, ") + kSummaryColumns + ") VALUES ($1" + placeholders + ")");
    for (const Frame& f : results.frames)
        tx.exec_params("INSERT INTO frames (run_id, n, t_s, png) VALUES ($1, $2, $3, $4)", run_id, f.n,
                       *pg_real_text(f.t_s), pqxx::binarystring(f.png.data(), f.png.size()));
    for (const RunFile& f : results.files)
        tx.exec_params("INSERT INTO run_files (run_id, name, content_type, data) VALUES ($1, $2, $3, $4)", run_id,
                       f.name, f.content_type, pqxx::binarystring(f.data.data(), f.data.size()));
}

std::optional<solver::RunSummary> pg_read_summary(pqxx::transaction_base& tx, std::int64_t run_id) {
    const auto r = tx.exec_params(std::string("SELECT ") + kSummaryColumns + " FROM summaries WHERE run_id = $1", run_id);
    if (r.empty()) return std::nullopt;
    const auto& row = r[0];
    const double nan = std::numeric_limits<double>::quiet_NaN();
    solver::RunSummary s;
    s.final_lateral_m = pg_real_or(row, 0, nan);
    s.max_lateral_m = pg_real_or(row, 1, nan);
    s.max_abs_force_Y_N = pg_real_or(row, 2, nan);
    s.mean_attack_angle_rad = pg_real_or(row, 3, nan);
    s.mean_edge_angle_rad = pg_real_or(row, 4, nan);
    s.sink_m = pg_real_or(row, 5, nan);
    s.turn_radius_m = pg_real_or(row, 6, std::numeric_limits<double>::infinity());
    s.skid = !row[7].is_null() && row[7].as<int>() != 0;
    s.left_slope = !row[8].is_null() && row[8].as<int>() != 0;
    s.left_slope_t_s = pg_real_or(row, 9, 0.0);
    s.steps = row[10].is_null() ? 0 : row[10].as<long>();
    s.particles = row[11].is_null() ? 0 : row[11].as<long>();
    s.wall_s = pg_real_or(row, 12, nan);
    s.particle_steps_per_s = pg_real_or(row, 13, nan);
    s.seed = row[14].is_null() ? 0 : static_cast<std::uint64_t>(row[14].as<std::int64_t>());
    s.version = row[15].is_null() ? "" : row[15].as<std::string>();
    return s;
}

std::optional<solver::RunRecord> pg_read_record(pqxx::transaction_base& tx, std::int64_t run_id, bool with_samples) {
    auto summary = pg_read_summary(tx, run_id);
    if (!summary) return std::nullopt;
    solver::RunRecord rec;
    rec.summary = *summary;
    const auto run = tx.exec_params("SELECT board_name, bed_index FROM runs WHERE id = $1", run_id);
    if (!run.empty()) {
        rec.board_name = run[0][0].as<std::string>();
        rec.bed_index = run[0][1].as<int>();
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (with_samples) {
        for (const auto& row : tx.exec_params(std::string("SELECT ") + kSampleColumns +
                                                  " FROM samples WHERE run_id = $1 ORDER BY step",
                                              run_id)) {
            solver::Sample s;
            s.t_s = pg_real_or(row, 0, nan);
            s.position_m = read3(row, 1);
            s.velocity_m_s = read3(row, 4);
            s.attitude = Eigen::Quaterniond(pg_real_or(row, 7, nan), pg_real_or(row, 8, nan), pg_real_or(row, 9, nan),
                                            pg_real_or(row, 10, nan));
            s.roll_pitch_yaw_rad = read3(row, 11);
            s.angular_velocity_rad_s = read3(row, 14);
            s.snow_force_N = read3(row, 17);
            s.snow_force_board_N = read3(row, 20);
            s.snow_torque_Nm = read3(row, 23);
            s.attack_angle_rad = pg_real_or(row, 26, nan);
            s.edge_angle_rad = pg_real_or(row, 27, nan);
            s.contacts = row[28].is_null() ? 0 : row[28].as<int>();
            s.bend_m = pg_real_or(row, 29, nan);
            s.twist_rad = pg_real_or(row, 30, nan);
            rec.samples.push_back(s);
        }
    }
    for (const auto& row : tx.exec_params(std::string("SELECT ") + kAverageColumns +
                                              " FROM averages WHERE run_id = $1 ORDER BY bin",
                                          run_id)) {
        solver::AverageBin b;
        b.t_start_s = pg_real_or(row, 0, nan);
        b.t_end_s = pg_real_or(row, 1, nan);
        b.snow_force_N = read3(row, 2);
        b.snow_force_board_N = read3(row, 5);
        b.attack_angle_rad = pg_real_or(row, 8, nan);
        b.edge_angle_rad = pg_real_or(row, 9, nan);
        b.y_m = pg_real_or(row, 10, nan);
        b.samples = row[11].is_null() ? 0 : row[11].as<int>();
        rec.averages.push_back(b);
    }
    for (const auto& row : tx.exec_params(std::string("SELECT ") + kProfileColumns +
                                              " FROM pressure_profiles WHERE run_id = $1 ORDER BY bin",
                                          run_id)) {
        rec.pressure.x_m.push_back(pg_real_or(row, 1, nan));
        rec.pressure.base_N_m.push_back(pg_real_or(row, 2, nan));
        rec.pressure.edge_N_m.push_back(pg_real_or(row, 3, nan));
        rec.pressure.samples = row[4].as<int>();
    }
    return rec;
}

std::optional<solver::RunRecord> PgStore::read_record(std::int64_t run_id, bool with_samples) {
    return transact([&](pqxx::work& tx) { return pg_read_record(tx, run_id, with_samples); });
}

std::optional<solver::RunSummary> PgStore::read_summary(std::int64_t run_id) {
    return transact([&](pqxx::work& tx) { return pg_read_summary(tx, run_id); });
}

std::vector<FrameInfo> PgStore::list_frames(std::int64_t run_id) {
    return transact([&](pqxx::work& tx) {
        std::vector<FrameInfo> out;
        for (const auto& row :
             tx.exec_params("SELECT n, t_s, octet_length(png) FROM frames WHERE run_id = $1 ORDER BY n", run_id))
            out.push_back({row[0].as<int>(), row[1].as<double>(), row[2].as<std::int64_t>()});
        return out;
    });
}

std::optional<std::string> PgStore::read_frame(std::int64_t run_id, std::int64_t n) {
    return transact([&](pqxx::work& tx) -> std::optional<std::string> {
        const auto r = tx.exec_params("SELECT png FROM frames WHERE run_id = $1 AND n = $2", run_id, n);
        if (r.empty()) return std::nullopt;
        return pqxx::binarystring(r[0][0]).str();
    });
}

std::optional<RunFile> PgStore::read_run_file(std::int64_t run_id, const std::string& name) {
    return transact([&](pqxx::work& tx) -> std::optional<RunFile> {
        const auto r =
            tx.exec_params("SELECT name, content_type, data FROM run_files WHERE run_id = $1 AND name = $2", run_id, name);
        if (r.empty()) return std::nullopt;
        return RunFile{r[0][0].as<std::string>(), r[0][1].as<std::string>(), pqxx::binarystring(r[0][2]).str()};
    });
}

}  // namespace snowdem::service
