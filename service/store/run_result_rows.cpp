#include "service/store/run_result_rows.h"

#include "service/store/result_columns.h"

#include <limits>

namespace snowdem::service {
namespace {

std::string placeholders(int first, int count) {
    std::string s;
    for (int i = 0; i < count; ++i) s += (i ? ", ?" : "?") + std::to_string(first + i);
    return s;
}

// Binds a vector at ?i, ?i+1, ?i+2; returns the next index.
int bind3(Statement& st, int i, const Eigen::Vector3d& v) {
    st.bind_finite(i, v.x()).bind_finite(i + 1, v.y()).bind_finite(i + 2, v.z());
    return i + 3;
}

Eigen::Vector3d read3(const Statement& st, int col) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {st.real_or(col, nan), st.real_or(col + 1, nan), st.real_or(col + 2, nan)};
}

void write_samples(Db& db, std::int64_t run_id, const std::vector<solver::Sample>& samples) {
    auto st = db.prepare(std::string("INSERT INTO samples (run_id, step, ") + kSampleColumns + ") VALUES (?1, ?2, " +
                         placeholders(3, kSampleValues) + ")");
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const solver::Sample& s = samples[k];
        st.bind(1, run_id).bind(2, static_cast<std::int64_t>(k)).bind_finite(3, s.t_s);
        int i = bind3(st, 4, s.position_m);
        i = bind3(st, i, s.velocity_m_s);
        st.bind_finite(i, s.attitude.w()).bind_finite(i + 1, s.attitude.x());
        st.bind_finite(i + 2, s.attitude.y()).bind_finite(i + 3, s.attitude.z());
        i = bind3(st, i + 4, s.roll_pitch_yaw_rad);
        i = bind3(st, i, s.angular_velocity_rad_s);
        i = bind3(st, i, s.snow_force_N);
        i = bind3(st, i, s.snow_force_board_N);
        i = bind3(st, i, s.snow_torque_Nm);
        st.bind_finite(i, s.attack_angle_rad).bind_finite(i + 1, s.edge_angle_rad).bind(i + 2, s.contacts);
        st.bind_finite(i + 3, s.bend_m).bind_finite(i + 4, s.twist_rad);
        st.run();
        st.reset();
    }
}

void write_averages(Db& db, std::int64_t run_id, const std::vector<solver::AverageBin>& bins) {
    auto st = db.prepare(std::string("INSERT INTO averages (run_id, bin, ") + kAverageColumns +
                         ") VALUES (?1, ?2, " + placeholders(3, 12) + ")");
    for (std::size_t k = 0; k < bins.size(); ++k) {
        const solver::AverageBin& b = bins[k];
        st.bind(1, run_id).bind(2, static_cast<std::int64_t>(k));
        st.bind_finite(3, b.t_start_s).bind_finite(4, b.t_end_s);
        int i = bind3(st, 5, b.snow_force_N);
        i = bind3(st, i, b.snow_force_board_N);
        st.bind_finite(i, b.attack_angle_rad).bind_finite(i + 1, b.edge_angle_rad);
        st.bind_finite(i + 2, b.y_m).bind(i + 3, b.samples);
        st.run();
        st.reset();
    }
}

void write_profile(Db& db, std::int64_t run_id, const solver::PressureProfile& p) {
    auto st = db.prepare(std::string("INSERT INTO pressure_profiles (run_id, ") + kProfileColumns +
                         ") VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    for (std::size_t k = 0; k < p.x_m.size(); ++k) {
        st.bind(1, run_id).bind(2, static_cast<std::int64_t>(k)).bind_finite(3, p.x_m[k]);
        st.bind_finite(4, p.base_N_m[k]).bind_finite(5, p.edge_N_m[k]).bind(6, p.samples);
        st.run();
        st.reset();
    }
}

void read_profile(Db& db, std::int64_t run_id, solver::PressureProfile& p) {
    auto st = db.prepare(std::string("SELECT ") + kProfileColumns + " FROM pressure_profiles WHERE run_id = ?1 ORDER BY bin");
    st.bind(1, run_id);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    while (st.step()) {
        p.x_m.push_back(st.real(1));
        p.base_N_m.push_back(st.real_or(2, nan));
        p.edge_N_m.push_back(st.real_or(3, nan));
        p.samples = static_cast<int>(st.int64(4));
    }
}

void write_summary(Db& db, std::int64_t run_id, const solver::RunSummary& s) {
    auto st = db.prepare(std::string("INSERT INTO summaries (run_id, ") + kSummaryColumns + ") VALUES (?1, " +
                         placeholders(2, 16) + ")");
    st.bind(1, run_id).bind_finite(2, s.final_lateral_m).bind_finite(3, s.max_lateral_m);
    st.bind_finite(4, s.max_abs_force_Y_N).bind_finite(5, s.mean_attack_angle_rad);
    st.bind_finite(6, s.mean_edge_angle_rad).bind_finite(7, s.sink_m).bind_finite(8, s.turn_radius_m);
    st.bind(9, s.skid ? 1 : 0).bind(10, s.left_slope ? 1 : 0).bind_finite(11, s.left_slope_t_s);
    st.bind(12, static_cast<std::int64_t>(s.steps)).bind(13, static_cast<std::int64_t>(s.particles));
    st.bind_finite(14, s.wall_s).bind_finite(15, s.particle_steps_per_s);
    st.bind(16, static_cast<std::int64_t>(s.seed)).bind(17, s.version);
    st.run();
}

}  // namespace

void write_results(Db& db, std::int64_t run_id, const RunResults& results) {
    for (const char* table : {"samples", "averages", "summaries", "pressure_profiles", "frames", "run_files"}) {
        auto del = db.prepare(std::string("DELETE FROM ") + table + " WHERE run_id = ?1");
        del.bind(1, run_id);
        del.run();
    }
    write_samples(db, run_id, results.record.samples);
    write_averages(db, run_id, results.record.averages);
    write_summary(db, run_id, results.record.summary);
    write_profile(db, run_id, results.record.pressure);
    auto fr = db.prepare("INSERT INTO frames (run_id, n, t_s, png) VALUES (?1, ?2, ?3, ?4)");
    for (const Frame& f : results.frames) {
        fr.bind(1, run_id).bind(2, f.n).bind_finite(3, f.t_s).bind_blob(4, f.png);
        fr.run();
        fr.reset();
    }
    auto fi = db.prepare("INSERT INTO run_files (run_id, name, content_type, data) VALUES (?1, ?2, ?3, ?4)");
    for (const RunFile& f : results.files) {
        fi.bind(1, run_id).bind(2, f.name).bind(3, f.content_type).bind_blob(4, f.data);
        fi.run();
        fi.reset();
    }
}

std::optional<solver::RunSummary> read_summary(Db& db, std::int64_t run_id) {
    auto st = db.prepare(std::string("SELECT ") + kSummaryColumns + " FROM summaries WHERE run_id = ?1");
    st.bind(1, run_id);
    if (!st.step()) return std::nullopt;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    solver::RunSummary s;
    s.final_lateral_m = st.real_or(0, nan);
    s.max_lateral_m = st.real_or(1, nan);
    s.max_abs_force_Y_N = st.real_or(2, nan);
    s.mean_attack_angle_rad = st.real_or(3, nan);
    s.mean_edge_angle_rad = st.real_or(4, nan);
    s.sink_m = st.real_or(5, nan);
    s.turn_radius_m = st.real_or(6, std::numeric_limits<double>::infinity());
    s.skid = st.int64(7) != 0;
    s.left_slope = st.int64(8) != 0;
    s.left_slope_t_s = st.real_or(9, 0.0);
    s.steps = static_cast<long>(st.int64(10));
    s.particles = static_cast<long>(st.int64(11));
    s.wall_s = st.real_or(12, nan);
    s.particle_steps_per_s = st.real_or(13, nan);
    s.seed = static_cast<std::uint64_t>(st.int64(14));
    s.version = st.text(15);
    return s;
}

std::optional<solver::RunRecord> read_record(Db& db, std::int64_t run_id, bool with_samples) {
    auto summary = read_summary(db, run_id);
    if (!summary) return std::nullopt;
    solver::RunRecord rec;
    rec.summary = *summary;
    {
        auto st = db.prepare("SELECT board_name, bed_index FROM runs WHERE id = ?1");
        st.bind(1, run_id);
        if (st.step()) {
            rec.board_name = st.text(0);
            rec.bed_index = static_cast<int>(st.int64(1));
        }
    }
    if (with_samples) {
        auto st = db.prepare(std::string("SELECT ") + kSampleColumns + " FROM samples WHERE run_id = ?1 ORDER BY step");
        st.bind(1, run_id);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        while (st.step()) {
            solver::Sample s;
            s.t_s = st.real_or(0, nan);
            s.position_m = read3(st, 1);
            s.velocity_m_s = read3(st, 4);
            s.attitude = Eigen::Quaterniond(st.real_or(7, nan), st.real_or(8, nan), st.real_or(9, nan),
                                            st.real_or(10, nan));
            s.roll_pitch_yaw_rad = read3(st, 11);
            s.angular_velocity_rad_s = read3(st, 14);
            s.snow_force_N = read3(st, 17);
            s.snow_force_board_N = read3(st, 20);
            s.snow_torque_Nm = read3(st, 23);
            s.attack_angle_rad = st.real_or(26, nan);
            s.edge_angle_rad = st.real_or(27, nan);
            s.contacts = static_cast<int>(st.int64(28));
            s.bend_m = st.real_or(29, nan);
            s.twist_rad = st.real_or(30, nan);
            rec.samples.push_back(s);
        }
    }
    auto st = db.prepare(std::string("SELECT ") + kAverageColumns + " FROM averages WHERE run_id = ?1 ORDER BY bin");
    st.bind(1, run_id);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    while (st.step()) {
        solver::AverageBin b;
        b.t_start_s = st.real_or(0, nan);
        b.t_end_s = st.real_or(1, nan);
        b.snow_force_N = read3(st, 2);
        b.snow_force_board_N = read3(st, 5);
        b.attack_angle_rad = st.real_or(8, nan);
        b.edge_angle_rad = st.real_or(9, nan);
        b.y_m = st.real_or(10, nan);
        b.samples = static_cast<int>(st.int64(11));
        rec.averages.push_back(b);
    }
    read_profile(db, run_id, rec.pressure);
    return rec;
}

std::vector<FrameInfo> list_frames(Db& db, std::int64_t run_id) {
    auto st = db.prepare("SELECT n, t_s, length(png) FROM frames WHERE run_id = ?1 ORDER BY n");
    st.bind(1, run_id);
    std::vector<FrameInfo> out;
    while (st.step()) out.push_back({static_cast<int>(st.int64(0)), st.real(1), st.int64(2)});
    return out;
}

std::optional<std::string> read_frame(Db& db, std::int64_t run_id, std::int64_t n) {
    auto st = db.prepare("SELECT png FROM frames WHERE run_id = ?1 AND n = ?2");
    st.bind(1, run_id).bind(2, n);
    if (!st.step()) return std::nullopt;
    return st.blob(0);
}

std::optional<RunFile> read_run_file(Db& db, std::int64_t run_id, const std::string& name) {
    auto st = db.prepare("SELECT name, content_type, data FROM run_files WHERE run_id = ?1 AND name = ?2");
    st.bind(1, run_id).bind(2, name);
    if (!st.step()) return std::nullopt;
    return RunFile{st.text(0), st.text(1), st.blob(2)};
}

}  // namespace snowdem::service
