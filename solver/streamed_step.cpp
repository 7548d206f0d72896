#include "streamed_step.h"

#include "block_claims.h"
#include "pair_forces.h"
#include "step_phases.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace snowdem::solver {

namespace {

constexpr std::uint32_t kStreamChunkRows = 256;  ///< rows of forces between two predicts (about half a bed's reach)

// A step's move bound with room for rounding: 1 % (the terms' own rounding
// is ~1e-16 of them) and 1e-9 skins (the positions' rounding, ~1e-17 m a
// step, for a bed so still that its bound is near zero) (m).
double padded_move_bound_m(const DemConfig& cfg, const DemState& s) {
    return 1.01 * s.work.next_move_bound_m + 1e-9 * cfg.skin_m;
}

// A world whose steps may be streamed at all: nothing but particle pairs
// (no board, no bonds, nobody asleep), and the switch on.
bool streams_at_all(const DemConfig& cfg, const DemState& s) {
    return cfg.fast.streamed_steps && !s.board && s.bonds.empty() && s.awake.empty() && !cfg.active_region.enabled;
}

struct StreamedStep {
    double pending_kick_speed2;  ///< the largest squared speed after the pending kick (m^2/s^2)
    double worst_speed2;         ///< the same after this step's kick, with `kick`
    MoveBoundTerms next;         ///< the terms of the next step's bound
};

// The predict and the forces at t + dt in one sweep over each block's rows,
// so that a particle's state comes into the caches once a step, not twice
// (the predict's pass and the force pass's). A row's partners lie at most
// `reach` rows after it: the predict runs that far ahead of the forces. First
// every block's first reach + chunk rows are predicted, which also covers the
// rows past each block's end that its last rows reach (the next blocks'
// first ones); after a barrier, each block streams. Then as
// forces_and_kick(), and the next step's bound: a row's forces are complete
// once its chunk is done, but for the first `reach` rows of a block, which
// the earlier blocks add to after the barrier.
StreamedStep streamed_predict_forces(const DemConfig& cfg, DemState& s, bool pending_kick, bool kick) {
    const int blocks = static_cast<int>(s.work.row_split.size()) - 1;
    const std::uint64_t reach = s.neighbors.reach;
    s.work.boundary.resize(blocks);
    std::vector<std::uint32_t> predicted_to(blocks);
    double speed2 = 0, worst2 = 0, v = 0, f = 0, f_old = 0;
    const auto reached = [&](std::uint32_t row, std::uint32_t end) {  // min(end, row + reach)
        return static_cast<std::uint32_t>(std::min<std::uint64_t>(end, row + reach));
    };
    BlockClaims lead_claims(blocks), claims(blocks), collect_claims(blocks);
#pragma omp parallel num_threads(std::min(blocks, omp_get_max_threads())) \
    reduction(max : speed2, worst2, v, f, f_old)
    {
        // (defined in the region: they add to its threads' copies of the maxima)
        const auto bound = [&](std::uint32_t lo, std::uint32_t hi) {
            f = std::max(f, largest_force_component_N(s, lo, hi));
        };
        const auto predict = [&](std::uint32_t lo, std::uint32_t hi) {
            const RowPredict r = predict_row_range(cfg, s, lo, hi, pending_kick, /*measure_moved=*/false);
            speed2 = std::max(speed2, r.kick_speed2_m2_s2);
            v = std::max(v, r.speed_m_s), f_old = std::max(f_old, r.old_force_N);
        };
        for_claimed_blocks(lead_claims, [&](int t) {
            const std::uint32_t a = s.work.row_split[t], b = s.work.row_split[t + 1];
            predicted_to[t] = std::min(b, reached(a, b) + kStreamChunkRows);
            predict(a, predicted_to[t]);
        });
#pragma omp barrier
        for_claimed_blocks(claims, [&](int t) {
            const std::uint32_t a = s.work.row_split[t], b = s.work.row_split[t + 1];
            s.work.boundary[t].clear();
            std::uint32_t done = predicted_to[t];
            for (std::uint32_t r = a; r < b; r += kStreamChunkRows) {
                const std::uint32_t e = std::min(b, r + kStreamChunkRows);
                if (const std::uint32_t want = reached(e, b); done < want) {
                    predict(done, want);
                    done = want;
                }
                pair_forces(cfg, s, r, e, b, s.particles.force_N.data(), s.particles.torque_Nm.data(),
                            s.work.boundary[t]);
                if (e > reached(a, b)) bound(std::max(r, reached(a, b)), e);
            }
        });
#pragma omp barrier
        for_claimed_blocks(collect_claims, [&](int t) {
            const std::uint32_t a = s.work.row_split[t], b = s.work.row_split[t + 1];
            collect_forces(s, t, a, b);
            bound(a, reached(a, b));
            if (kick) worst2 = std::max(worst2, kick_particles(cfg, s, a, b));
        });
    }
    return {speed2, worst2, {v, f, f_old, s.work.largest_inverse_mass_per_kg}};
}

}  // namespace

// Whether this step may run as one sweep with the same bits as its predict
// and force pass apart: streams_at_all(), and no list rebuild possible, as
// the last step bounded it (a rebuild needs the predict of every particle
// before any force).
bool streamable(const DemConfig& cfg, const DemState& s) {
    return streams_at_all(cfg, s) && s.work.moved_bound_m + padded_move_bound_m(cfg, s) < 0.5 * cfg.skin_m;
}

// Whether the steps after this one may be streamed, with the forces at t
// complete: the bound of the next step's moves, from the predict's maxima
// and those of the new forces over every stepped row.
void bound_next_move(const DemConfig& cfg, DemState& s, const PredictResult& predicted) {
    s.work.next_move_bound_m = std::numeric_limits<double>::infinity();
    if (!streams_at_all(cfg, s)) return;
    const int blocks = static_cast<int>(s.work.row_split.size()) - 1;
    double f = 0;
#pragma omp parallel for num_threads(std::min(blocks, omp_get_max_threads())) reduction(max : f)
    for (int t =
        0; t < blocks; ++t) f = std::max(f, largest_force_component_N(s, s.work.row_split[t], s.work.row_split[t + 1]));
    s.work.next_move_bound_m =
        next_move_bound_m(cfg, {predicted.speed_m_s, f, predicted.old_force_N, s.work.largest_inverse_mass_per_kg});
}

// One step as one sweep (streamable() said so): the same bits as
// step_once()'s phases, which would find no rebuild due. Only the failure
// path differs: the pending kick's speed check comes after the forces (it
// needs every particle's kick), so a NumericalFailure leaves the step's
// forces done, and with this step's own kick done too the fastest particle
// it names is looked for among the kicked velocities.
void step_once_streamed(const DemConfig& cfg, DemState& s, bool kick_pending, bool leave_kick) {
    s.particles.force_N.swap(s.work.force_old_N);
    s.particles.torque_Nm.swap(s.work.torque_old_Nm);
    const StreamedStep r = streamed_predict_forces(cfg, s, kick_pending, !leave_kick);
    if (kick_pending) check_particles(cfg, s, r.pending_kick_speed2);  // (the last step's)
    s.t_s += cfg.dt_s;
    ++s.step;
    ++s.streamed_steps;
    s.work.moved_bound_m += padded_move_bound_m(cfg, s);  // (its moves are not measured: no reference read)
    s.work.next_move_bound_m = next_move_bound_m(cfg, r.next);
    if (!leave_kick) check_particles(cfg, s, r.worst_speed2);
}

}  // namespace snowdem::solver
