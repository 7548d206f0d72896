#include "board_mesh.h"

#include "solver/flex/bent_board.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace snowdem::render {

namespace {
/// |x| of the tip on the side `sign` (+1 nose, -1 tail): half_width is > 0 on
/// the board and 0 beyond the tips, so bisect for the edge.
double tip_distance(const solver::BoardShape& shape, double sign) {
    if (!(shape.half_width(0) > 0)) throw std::invalid_argument("board has no width at its centre");
    double lo = 0, hi = std::max(shape.bounding_radius(), shape.design().length_m);
    for (int i = 0; i < 60; ++i) {
        const double mid = (lo + hi) / 2;
        (shape.half_width(sign * mid) > 0 ? lo : hi) = mid;
    }
    return lo;
}
}  // namespace

double board_tip_x(const solver::BoardShape& shape) { return tip_distance(shape, +1); }

TriangleMesh make_board_mesh(const solver::BoardShape& shape, int stations) {
    if (stations < 3) throw std::invalid_argument("make_board_mesh: need at least 3 stations");
    const double nose = tip_distance(shape, +1);
    const double tail = -tip_distance(shape, -1);
    // End sections sit a hair inside the tips so that each has a width; the
    // caps are then too small to see.
    const double inset = 1e-4 * (nose - tail);
    const double t = shape.design().thickness_m;

    TriangleMesh mesh;
    mesh.vertices.reserve(4 * stations);
    for (int i = 0; i < stations; ++i) {
        // Cosine spacing: dense at both tips, where the planform curves fastest.
        const double u = 0.5 - 0.5 * std::cos(std::numbers::pi * i / (stations - 1));
        const double x = (tail + inset) + u * ((nose - inset) - (tail + inset));
        const double hw = shape.half_width(x);
        const double zb = -t / 2 + shape.kick(x);
        const double zt = zb + t;
        // ring order: 0 base left, 1 base right, 2 top right, 3 top left
        mesh.vertices.emplace_back(float(x), float(hw), float(zb));
        mesh.vertices.emplace_back(float(x), float(-hw), float(zb));
        mesh.vertices.emplace_back(float(x), float(-hw), float(zt));
        mesh.vertices.emplace_back(float(x), float(hw), float(zt));
    }
    constexpr BoardFace kRingFace[4] = {BoardFace::kBase, BoardFace::kSide, BoardFace::kTop, BoardFace::kSide};
    auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, BoardFace f) {
        mesh.triangles.push_back({a, b, c});
        mesh.faces.push_back(f);
    };
    for (int i = 0; i + 1 < stations; ++i) {
        const std::uint32_t a = 4 * i, b = 4 * (i + 1);
        for (std::uint32_t j = 0; j < 4; ++j) {
            const std::uint32_t k = (j + 1) % 4;
            // (a_j, b_j, b_k) and (a_j, b_k, a_k): outward with the ring order above
            add(a + j, b + j, b + k, kRingFace[j]);
            add(a + j, b + k, a + k, kRingFace[j]);
        }
    }
    const std::uint32_t n = 4 * (stations - 1);
    add(0, 1, 2, BoardFace::kCap);  // tail cap faces -x
    add(0, 2, 3, BoardFace::kCap);
    add(n + 0, n + 2, n + 1, BoardFace::kCap);  // nose cap faces +x
    add(n + 0, n + 3, n + 2, BoardFace::kCap);
    return mesh;
}

TriangleMesh bend_board_mesh(TriangleMesh mesh, const solver::flex::FlexBody& flex) {
    for (Eigen::Vector3f& v : mesh.vertices)
        v = solver::flex::bent_point(flex.model->system, flex.beam.u, v.cast<double>()).cast<float>();
    return mesh;
}

}  // namespace snowdem::render
