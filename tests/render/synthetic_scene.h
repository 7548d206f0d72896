#pragma once
// A fixed, hand-built scene for the render tests and the render benchmark: a
// bed of spheres on a regular grid, a board resting on it, and a groove of
// displaced particles behind the board.
#include "solver/board_shape.h"
#include "solver/observer.h"
#include "solver/particles.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace snowdem::render::testing {

struct SceneOptions {
    double bed_length_m = 3.0, bed_width_m = 1.2;
    double radius_m = 0.01;
    long particles = 0;        ///< 0: `layers` full layers; else fill layers up to this count
    int layers = 2;
    double board_x_m = 2.0;    ///< board centre, slope frame (m)
    double sidecut_radius_m = 5.0;
    double edge_angle_rad = 0.0;  ///< + : +y edge down
    double groove_half_width_m = 0.12;
    double groove_displacement_m = 0.05;  ///< beyond the default full scale: the top colour
};

/// Owns everything its FrameView points to; not copyable.
struct SyntheticScene {
    solver::Particles particles;
    solver::BoardShape shape;
    solver::FrameView view;
    SceneOptions options;

    explicit SyntheticScene(const SceneOptions& o = {}) : shape(design(o)), options(o) {
        const double r = o.radius_m, d = 2 * r;
        const int nx = int(o.bed_length_m / d), ny = int(o.bed_width_m / d);
        const long per_layer = long(nx) * ny;
        const int layers = o.particles > 0 ? int((o.particles + per_layer - 1) / per_layer) : o.layers;
        const double tail_x = o.board_x_m - shape.design().length_m / 2;
        for (int k = 0; k < layers; ++k)
            for (int i = 0; i < nx; ++i)
                for (int j = 0; j < ny; ++j) {
                    if (o.particles > 0 && long(particles.size()) >= o.particles) break;
                    // layer k sits in the hollows of layer k-1 (offset by r), 1.7 r higher
                    const double x = r + d * i + (k % 2) * r * 0.5, y = -o.bed_width_m / 2 + r + d * j + (k % 2) * r * 0.5;
                    const double z = r + 1.7 * r * k;
                    particles.add(x, y, z, r, 4.0 / 3.0 * std::numbers::pi * r * r * r * 917.0,
                                  k == 0 ? solver::kFixed : solver::kMobile);
                    // the groove: pushed down along the board's straight path, behind its tail
                    if (x < tail_x && x > 0.2 && std::abs(y) < o.groove_half_width_m)
                        particles.settled_position_m[3 * (particles.size() - 1) + 2] += o.groove_displacement_m;
                }
        view.t_s = 0.5;
        view.particles = &particles;
        view.shape = &shape;
        view.board_position_m = Eigen::Vector3d(o.board_x_m, 0.0, top_z() + 0.5 * shape.design().thickness_m);
        view.board_attitude = Eigen::Quaterniond(Eigen::AngleAxisd(-o.edge_angle_rad, Eigen::Vector3d::UnitX()));
        view.slope_angle_rad = 10.0 * std::numbers::pi / 180;
        view.bed_length_m = o.bed_length_m;
        view.bed_width_m = o.bed_width_m;
    }
    SyntheticScene(const SyntheticScene&) = delete;
    SyntheticScene& operator=(const SyntheticScene&) = delete;

    /// Top of the highest layer (m).
    double top_z() const {
        double z = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
            z = std::max(z, particles.position_m[3 * i + 2] + particles.radius_m[i]);
        return z;
    }
    /// Index of the top-layer particle nearest (x, y).
    std::size_t top_particle_near(double x, double y) const {
        double z_top = 0;
        for (std::size_t i = 0; i < particles.size(); ++i) z_top = std::max(z_top, particles.position_m[3 * i + 2]);
        std::size_t best = 0;
        double best_distance = 1e30;
        for (std::size_t i = 0; i < particles.size(); ++i) {
            const double* p = &particles.position_m[3 * i];
            if (p[2] < z_top - 0.5 * particles.radius_m[i]) continue;
            const double distance = std::hypot(p[0] - x, p[1] - y);
            if (distance < best_distance) best_distance = distance, best = i;
        }
        return best;
    }

private:
    static solver::BoardDesign design(const SceneOptions& o) {
        solver::BoardDesign d;
        d.name = "synthetic R" + std::to_string(int(o.sidecut_radius_m));
        d.sidecut_radius_m = o.sidecut_radius_m;
        return d;
    }
};

}  // namespace snowdem::render::testing
