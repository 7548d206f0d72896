#pragma once
// The board's closed mesh as a binary STL file for CAD.
#include "solver/board_shape.h"
#include "solver/flex/flex_body.h"

#include <filesystem>

namespace snowdem::render {

/// Writes make_board_mesh(shape) as binary STL in millimetres (the unit CAD
/// tools assume for STL), body frame: x to the nose, y left, z up from the
/// base, origin at the board centre. Throws std::runtime_error naming the path.
void write_board_stl(const solver::BoardShape& shape, const std::filesystem::path& path);

/// The same for the board bent and twisted as `flex`'s beam is now
/// (bend_board_mesh), in the body frame of the board's mean motion.
void write_bent_board_stl(const solver::BoardShape& shape, const solver::flex::FlexBody& flex,
                          const std::filesystem::path& path);

}  // namespace snowdem::render
