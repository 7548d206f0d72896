// The flexible board drawn bent: its mesh and STL follow the beam's
// deflection and twist where and by as much as the beam says, a frame moves
// only where the beam does, and at rest (flat camber) all three are the rigid
// board's to the bit.
#include "render/board_mesh.h"
#include "render/board_stl.h"
#include "render/frame_renderer.h"
#include "solver/flex/flex_body.h"
#include "synthetic_scene.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

namespace snowdem::render {
namespace {

using solver::flex::FlexBody;

constexpr double kDt_s = 2e-5;  // a DEM step: only the stepper's sub-steps depend on it

solver::BoardDesign flexible_design(double sidecut_radius_m) {
    solver::BoardDesign d;
    d.name = "flex R" + std::to_string(int(sidecut_radius_m));
    d.sidecut_radius_m = sidecut_radius_m;
    d.flex.flexible = true;
    return d;
}

FlexBody at_rest(const solver::BoardDesign& d) {
    return solver::flex::flex_at_rest(solver::flex::make_flex_model(d, kDt_s));
}

/// The beam bent into w(x) = a x^2 and twisted by phi(x) = b x: both exact in
/// the elements' shape functions (Hermite cubic, linear), so the beam says
/// the same at every x as at its nodes.
void bend_and_twist(FlexBody& body, double a_1_m, double b_rad_m) {
    const auto& s = body.model->system;
    for (int i = 0; i < s.nodes(); ++i) {
        const double x = s.node_x_m[i];
        body.beam.u[s.deflection_dof(i)] = a_1_m * x * x;
        body.beam.u[s.slope_dof(i)] = 2 * a_1_m * x;
        body.beam.u[s.twist_dof(i)] = b_rad_m * x;
    }
}

std::string file_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

/// Vertex k of the STL's triangle t (mm), read as the file holds it.
Eigen::Vector3f stl_vertex(const std::string& bytes, std::size_t t, int k) {
    float v[3];
    std::memcpy(v, bytes.data() + 84 + 50 * t + 12 * (1 + k), sizeof v);
    return {v[0], v[1], v[2]};
}

TEST(BentBoardMesh, AtRestWithFlatCamberIsTheRigidMeshToTheBit) {
    const solver::BoardDesign d = flexible_design(10);
    const solver::BoardShape shape(d);
    const TriangleMesh rigid = make_board_mesh(shape);
    const TriangleMesh bent = bend_board_mesh(rigid, at_rest(d));
    ASSERT_EQ(bent.vertices.size(), rigid.vertices.size());
    for (std::size_t k = 0; k < rigid.vertices.size(); ++k)
        ASSERT_EQ(std::memcmp(bent.vertices[k].data(), rigid.vertices[k].data(), 3 * sizeof(float)), 0) << "vertex " << k;
    EXPECT_EQ(bent.triangles, rigid.triangles);
    EXPECT_EQ(bent.faces, rigid.faces);
}

TEST(BentBoardStl, AtRestItsTrianglesAreTheRigidFilesBytes) {
    const solver::BoardDesign d = flexible_design(10);
    const solver::BoardShape shape(d);
    const auto dir = std::filesystem::temp_directory_path();
    const auto rigid = dir / "snowdem_bent_test_rigid.stl", bent = dir / "snowdem_bent_test_rest.stl";
    write_board_stl(shape, rigid);
    write_bent_board_stl(shape, at_rest(d), bent);
    const std::string a = file_bytes(rigid), b = file_bytes(bent);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_GT(a.size(), 84u);
    EXPECT_TRUE(a.compare(80, std::string::npos, b, 80, std::string::npos) == 0);  // all but the header's text
    EXPECT_NE(b.substr(0, 80).find("bent"), std::string::npos);
    std::filesystem::remove(rigid);
    std::filesystem::remove(bent);
}

TEST(BentBoardStl, NoseLiftsByTheBeamsDeflectionAndTurnsByItsTwist) {
    const solver::BoardDesign d = flexible_design(10);
    const solver::BoardShape shape(d);
    FlexBody body = at_rest(d);
    const double half_length_m = d.length_m / 2;
    const double tip_lift_m = 0.02, tip_twist_rad = 3 * std::numbers::pi / 180;
    bend_and_twist(body, tip_lift_m / (half_length_m * half_length_m), tip_twist_rad / half_length_m);

    const auto dir = std::filesystem::temp_directory_path();
    const auto rigid_path = dir / "snowdem_bent_test_flat.stl", bent_path = dir / "snowdem_bent_test_bent.stl";
    write_board_stl(shape, rigid_path);
    write_bent_board_stl(shape, body, bent_path);
    const std::string rigid = file_bytes(rigid_path), bent = file_bytes(bent_path);
    std::filesystem::remove(rigid_path);
    std::filesystem::remove(bent_path);
    ASSERT_EQ(rigid.size(), bent.size());

    // The last two triangles close the nose: (n + 0, n + 2, n + 1), (n + 0,
    // n + 3, n + 2) of the nose station's ring, base left n + 0, base right n + 1.
    const std::size_t count = (rigid.size() - 84) / 50;
    const Eigen::Vector3f base_left = stl_vertex(rigid, count - 2, 0), base_right = stl_vertex(rigid, count - 2, 2);
    const Eigen::Vector3f bent_left = stl_vertex(bent, count - 2, 0), bent_right = stl_vertex(bent, count - 2, 2);
    ASSERT_GT(base_left.y(), 0.f);
    ASSERT_LT(base_right.y(), 0.f);
    const double x_m = 1e-3 * base_left.x(), half_width_m = 1e-3 * base_left.y(), z_m = 1e-3 * base_left.z();
    ASSERT_GT(x_m, 0.99 * half_length_m);  // the nose tip
    const solver::flex::BeamPoint beam = solver::flex::beam_point(body.model->system, body.beam.u, x_m);
    EXPECT_GT(beam.deflection_m, 0.99 * tip_lift_m);

    // The base at the nose, lifted by w and turned by phi about the axis:
    //   z' = z cos(phi) + y sin(phi) + w at y = +-half_width,
    // so the pair's mean rises by w + z (cos(phi) - 1) and their difference
    // is 2 half_width sin(phi). The vertices went through floats twice (m,
    // then mm), half a float's step each, under 2e-9 m at 5 cm: 2e-8 m holds
    // the mean's and the difference's rounding.
    const double rounding_m = 2e-8;
    const double lift_m = 1e-3 * (0.5 * (bent_left.z() + bent_right.z()) - base_left.z());
    EXPECT_NEAR(lift_m, beam.deflection_m + z_m * (std::cos(beam.twist_rad) - 1), rounding_m);
    EXPECT_NEAR(1e-3 * (bent_left.z() - bent_right.z()), 2 * half_width_m * std::sin(beam.twist_rad), rounding_m);
    EXPECT_NEAR(beam.twist_rad, tip_twist_rad * x_m / half_length_m, 1e-9);
}

TEST(BentBoardMesh, CentreStaysWhereTheBeamDoesNotMove) {
    const solver::BoardDesign d = flexible_design(10);
    const solver::BoardShape shape(d);
    FlexBody body = at_rest(d);
    bend_and_twist(body, 0.03, 0.05);  // w(0) = 0, dw/dx(0) = 0, phi(0) = 0
    const TriangleMesh rigid = make_board_mesh(shape), bent = bend_board_mesh(rigid, body);
    int centre = 0;
    for (std::size_t k = 0; k < rigid.vertices.size(); ++k) {
        const double x = rigid.vertices[k].x();
        const double moved_m = (bent.vertices[k] - rigid.vertices[k]).cast<double>().norm();
        if (std::abs(x) < 1e-3) {
            ++centre;
            // w, slope and phi all vanish to first order in x: 0.03 x^2, 0.06 x z, 0.05 x |y|
            EXPECT_LT(moved_m, 1e-5) << "vertex " << k << " at x = " << x;
        } else if (std::abs(x) > 0.5) {
            EXPECT_GT(moved_m, 0.5 * 0.03 * x * x) << "vertex " << k << " at x = " << x;
        }
    }
    EXPECT_EQ(centre, 4);  // the middle station's ring (161 stations, cosine spacing)
}

// A frame of the board with only its nose node lifted differs from the
// rigid board's only around the nose: the other elements do not move.
TEST(BentBoardFrame, DiffersFromTheRigidOnlyWhereTheBeamMoves) {
    testing::SceneOptions o;
    o.sidecut_radius_m = 10;
    testing::SyntheticScene scene(o);
    const solver::BoardDesign d = flexible_design(10);
    ASSERT_EQ(d.length_m, scene.shape.design().length_m);
    FlexBody body = at_rest(d);
    FrameRendererSettings settings;
    settings.info = false;  // the panel's text is the same either way
    settings.width = 640, settings.height = 360;
    FrameRenderer renderer(settings);
    const Image rigid = renderer.render(scene.view);

    solver::FrameView view = scene.view;
    view.flex = &body;
    const Image rest = renderer.render(view);
    ASSERT_EQ(rest.rgba.size(), rigid.rgba.size());
    EXPECT_TRUE(rest.rgba == rigid.rgba) << "at rest the bent board is the rigid one";

    const auto& s = body.model->system;
    const int nose = s.nodes() - 1;
    body.beam.u[s.deflection_dof(nose)] = 0.05;  // the last element's Hermite cubic rises to 5 cm at the tip
    const Image lifted = renderer.render(view);
    const Image again = renderer.render(scene.view);  // the rigid board is uploaded again
    EXPECT_TRUE(again.rgba == rigid.rgba);

    // where the last element's board, bent or not, projects: its box, 2 px
    // wider, from the station before it (its quad leans on the first inside)
    const Camera cam = renderer.camera(view);
    const TriangleMesh flat = make_board_mesh(scene.shape), bent = bend_board_mesh(flat, body);
    double from_x = -d.length_m;
    for (const Eigen::Vector3f& v : flat.vertices)
        if (v.x() < s.node_x_m[nose - 1]) from_x = std::max(from_x, double(v.x()));
    Eigen::AlignedBox2d box;
    for (const TriangleMesh* mesh : {&flat, &bent})
        for (std::size_t k = 0; k < flat.vertices.size(); ++k) {
            if (flat.vertices[k].x() < from_x) continue;
            const Eigen::Vector3d p = view.board_position_m + view.board_attitude * mesh->vertices[k].cast<double>();
            const auto px = cam.project(p);
            ASSERT_TRUE(px);
            box.extend(*px);
        }
    const Eigen::Vector2d margin(2, 2), low = box.min() - margin, high = box.max() + margin;
    box.extend(low).extend(high);
    int changed = 0, outside = 0;
    for (int y = 0; y < lifted.height; ++y)
        for (int x = 0; x < lifted.width; ++x) {
            if (lifted.at(x, y) == rigid.at(x, y)) continue;
            ++changed;
            outside += !box.contains(Eigen::Vector2d(x + 0.5, y + 0.5));
        }
    EXPECT_GT(changed, 20) << "the lifted nose shows";
    EXPECT_EQ(outside, 0) << "of " << changed << " changed pixels, outside the nose's box " << box.min().transpose()
                          << " .. " << box.max().transpose();
}

}  // namespace
}  // namespace snowdem::render
