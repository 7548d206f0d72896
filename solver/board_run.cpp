// One board on one bed (docs/model.md): place the board on the settled
// snow, step the DEM world, record, stop at the end or when it leaves the slope.
#include "board_run.h"

#include "dem_world.h"
#include "errors.h"
#include "recorder.h"
#include "time_step.h"
#include "version.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace snowdem::solver {

using Eigen::Vector3d;

double choose_time_step(const SnowParams& snow, const BoardDesign&, const RunParams& run) {
    // particle-particle between the smallest spheres is the stiffest contact:
    // particle-board (m* = m) and board-base (m* = board mass) are slower
    const double t_c = shortest_contact_time(snow);
    if (run.dt_s == 0) return t_c / 20;
    if (run.dt_s > t_c / 10)
        throw InvalidScenario("run.dt_s = " + std::to_string(run.dt_s) + " s exceeds t_c/10 = " +
                              std::to_string(t_c / 10) + " s (contact duration t_c = " + std::to_string(t_c) +
                              " s); leave dt_s at 0 for t_c/20");
    return run.dt_s;
}

namespace {

// Height (slope frame z) of the highest snow under the board's footprint (m).
double snow_top_under(const Particles& p, const BoardShape& shape, const Vector3d& centre) {
    double top = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.flag[i] == kLost) continue;
        const double x = p.position_m[3 * i] - centre.x(), y = p.position_m[3 * i + 1] - centre.y();
        if (std::abs(x) > shape.design().length_m / 2 || std::abs(y) > shape.half_width(x) + p.radius_m[i]) continue;
        // the base rises by the kick at the nose and tail
        top = std::max(top, p.position_m[3 * i + 2] + p.radius_m[i] - shape.kick(x));
    }
    return top;
}

double lowest_camber_m(const flex::ProfileTable& camber) {
    return *std::min_element(camber.value.begin(), camber.value.end());
}

bool on_bed(const Vector3d& x, const BedParams& bed) {
    return x.x() >= 0 && x.x() <= bed.length_m && std::abs(x.y()) <= bed.width_m / 2;
}

}  // namespace

RunRecord run_board(const Study& study, const BoardDesign& board, const SnowBed& bed, int bed_index,
                    const Observer& observer) {
    const Study one = one_board_study(study, board);  // its run holds a run sweep's value of this board
    if (const std::string why = check(one); !why.empty()) throw InvalidScenario(why);
    const RunParams& run = one.run;
    const double theta = bed.bed.slope_angle_rad;

    DemConfig cfg;
    cfg.particle = particle_contact_params(bed.snow);
    cfg.board = board_contact_params(study.snow);  // friction_board is not part of the bed
    cfg.gravity_m_s2 = 9.81 * Vector3d(std::sin(theta), 0, -std::cos(theta));
    cfg.dt_s = choose_time_step(bed.snow, board, run);
    cfg.skin_m = run.skin_m > 0 ? run.skin_m : 0.1 * bed.snow.particle_diameter_m;
    cfg.speed_limit_m_s = run.speed_limit_m_s;
    cfg.active_region = ActiveRegionParams(run);
    cfg.force_blocks = kRunForceBlocks;
    cfg.pair_precision = pair_precision_of(run);
    cfg.bond = bond_params(bed.snow);

    DemState s;
    s.particles = bed.particles;
    s.neighbors = neighbor_list_from_contacts(s.particles.size(), bed.contacts);
    s.bonds.bonds = bed.bonds;

    BoardBody body{BoardShape(board), {}, {}, run.torques, {}, {}, 0, {}, {}, {}};
    body.props.mass_kg = board.board_mass_kg + board.rider_mass_kg;  // the rider moves with the centre
    body.props.inertia_kg_m2 = board.inertia_kg_m2;
    body.edge_control = run.edge_control;
    if (run.rider.at_height) body.rider = make_rider_leg(run.rider, board);
    if (board.flex.flexible) body.flex = flex::flex_at_rest(flex::make_flex_model(board, cfg.dt_s));
    Vector3d start(run.start_from_uphill_m, 0, 0);
    // the base rests just on the highest snow under it (no initial overlap),
    // a rocker's lowest point too
    start.z() = snow_top_under(s.particles, body.shape, start) + board.thickness_m / 2 + 1e-4;
    if (body.flex) start.z() += std::max(0.0, -lowest_camber_m(body.flex->model->system.properties.camber_m));
    body.state.position_m = start;
    body.state.velocity_m_s = Vector3d(run.initial_speed_m_s, 0, 0);  // down the fall line
    s.board = std::move(body);
    dem_initialize(cfg, s);

    RunRecord rec;
    rec.board_name = board.name;
    rec.bed_index = bed_index;
    const long total_steps = static_cast<long>(std::ceil(run.duration_s / cfg.dt_s - 1e-9));
    const long output_every = std::max(1L, std::lround(run.output_interval_s / cfg.dt_s));
    const long frame_every =
        observer.frame_interval_s > 0 ? std::max(1L, std::lround(observer.frame_interval_s / cfg.dt_s)) : 0;
    const long progress_every = std::max(1L, total_steps / 200);
    const long n_mobile = static_cast<long>(s.particles.count(kMobile));
    rec.samples.reserve(total_steps / output_every + 2);

    auto frame = [&] {
        FrameView v;
        v.t_s = s.t_s;
        v.particles = &s.particles;
        v.board_position_m = s.board->state.position_m;
        v.board_attitude = s.board->state.attitude;
        v.shape = &s.board->shape;
        v.flex = s.board->flex ? &*s.board->flex : nullptr;
        v.slope_angle_rad = theta;
        v.bed_length_m = bed.bed.length_m;
        v.bed_width_m = bed.bed.width_m;
        v.bonds = static_cast<long>(s.bonds.bonds.size());
        v.bonds_broken = s.bonds.broke_count;
        observer.on_frame(v);
    };
    // a sample, and over the summary's window the pressure profile's too
    const auto record = [&] {
        rec.samples.push_back(make_sample(*s.board, s.t_s, theta));
        if (s.t_s >= run.steering_end_s) add_to_profile(*s.board, rec.pressure);
    };
    const auto start_time = std::chrono::steady_clock::now();
    record();
    if (frame_every && observer.on_frame) frame();
    const std::string phase = "run " + board.name + " bed " + std::to_string(bed_index + 1);
    const auto off_bed = [&](const DemState& st) { return !on_bed(st.board->state.position_m, bed.bed); };
    const bool watched = observer.on_progress || observer.threads;
    // the caller's thread count again when the run ends, however it ends
    struct RestoreThreads {
        int threads = omp_get_max_threads();
        ~RestoreThreads() { omp_set_num_threads(threads); }
    } restore_threads;
    for (long step = 0; step < total_steps;) {
        // step up to the next step something looks at (dem_steps fuses the steps between)
        const auto next_multiple = [&](long every) { return (step / every + 1) * every; };
        long next = std::min(total_steps, next_multiple(output_every));
        if (frame_every && observer.on_frame) next = std::min(next, next_multiple(frame_every));
        if (watched) next = std::min(next, next_multiple(progress_every));
        step += dem_steps(cfg, s, next - step, off_bed);
        if (step % output_every == 0 || step == total_steps) record();
        if (frame_every && observer.on_frame && step % frame_every == 0) frame();
        if (off_bed(s)) {
            if (step % output_every) record();
            rec.summary.left_slope = true;
            rec.summary.left_slope_t_s = s.t_s;
            break;
        }
        if (observer.threads && step % progress_every == 0) {
            // this thread's later parallel regions; the force pass keeps its blocks
            const int threads = observer.threads();
            if (threads > 0 && threads != omp_get_max_threads()) omp_set_num_threads(threads);
        }
        if (observer.on_progress && step % progress_every == 0) {
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
            Progress pr;
            pr.phase = phase;
            pr.fraction = static_cast<double>(step) / total_steps;
            pr.particle_steps_per_s = elapsed > 0 ? n_mobile * static_cast<double>(step) / elapsed : 0;
            pr.eta_s = elapsed * (1 - pr.fraction) / pr.fraction;
            if (!observer.on_progress(pr)) throw Cancelled();
        }
    }
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();

    finish_profile(rec.pressure);
    rec.averages = bin_averages(rec.samples, run.average_window_s);
    const bool left = rec.summary.left_slope;
    const double left_t = rec.summary.left_slope_t_s;
    rec.summary = summarize(rec.samples, rec.averages, run, theta, bed.surface_height_m, board.thickness_m);
    rec.summary.left_slope = left;
    rec.summary.left_slope_t_s = left_t;
    rec.summary.steps = s.step;
    rec.summary.particles = n_mobile;
    rec.summary.wall_s = wall_s;
    rec.summary.particle_steps_per_s = wall_s > 0 ? n_mobile * static_cast<double>(s.step) / wall_s : 0;
    rec.summary.seed = bed.seed;
    rec.summary.version = kVersion;
    return rec;
}

}  // namespace snowdem::solver
