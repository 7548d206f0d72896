#pragma once
// The board as a closed triangle mesh built from solver::BoardShape, the same
// half_width(x) and kick(x) the physics uses: the planform with its sidecut,
// the kick at nose and tail, and the thickness. Body frame (m).
#include "solver/board_shape.h"
#include "solver/flex/flex_body.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace snowdem::render {

/// Which surface a triangle belongs to (the renderer colours them apart).
enum class BoardFace : std::uint8_t { kBase, kTop, kSide, kCap };

struct TriangleMesh {
    std::vector<Eigen::Vector3f> vertices;             ///< (m), body frame
    std::vector<std::array<std::uint32_t, 3>> triangles;  ///< counter-clockwise seen from outside
    std::vector<BoardFace> faces;                      ///< (triangles) surface of each triangle
};

/// Closed, consistently oriented mesh of the board: `stations` cross-sections
/// (rectangles: base, right side, top, left side) from tail to nose, each pair
/// joined by 8 triangles, and the two end sections closed by 2 triangles each:
/// 8 (stations - 1) + 4 triangles. Stations crowd toward the tips, where the
/// rounded nose and tail change fastest. Every edge is shared by exactly two
/// triangles.
TriangleMesh make_board_mesh(const solver::BoardShape& shape, int stations = 161);

/// The mesh carried onto the board as its beam bends and twists it
/// (flex/bent_board.h's bent_point: the surface the contacts see), each
/// vertex by its own station's deflection, slope and twist; the faces as
/// they were. Body frame (m).
TriangleMesh bend_board_mesh(TriangleMesh mesh, const solver::flex::FlexBody& flex);

/// Body x of the nose tip (> 0) where half_width falls to zero (m).
double board_tip_x(const solver::BoardShape& shape);

}  // namespace snowdem::render
