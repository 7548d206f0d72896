// The ParaView frames' board outline: a flexible board's follows its beam,
// each point lifted by the deflection at its station; at rest it is the
// rigid board's, file for file.
#include "service/export/vtk_writer.h"
#include "solver/board_shape.h"
#include "solver/flex/flex_body.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace snowdem::test {
namespace {

std::string file_text(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), {}};
}

// The points of a frame without particles: the outline alone.
std::vector<Eigen::Vector3d> outline_points(const std::string& vtp) {
    const std::string open = "NumberOfComponents=\"3\" format=\"ascii\">\n";
    const auto from = vtp.find(open) + open.size(), to = vtp.find("</DataArray>", from);
    std::istringstream in(vtp.substr(from, to - from));
    std::vector<Eigen::Vector3d> out;
    double x, y, z;
    while (in >> x >> y >> z) out.emplace_back(x, y, z);
    return out;
}

std::vector<Eigen::Vector3d> write_frame(const std::string& dir, const solver::BoardShape& shape,
                                         const solver::flex::FlexBody* flex) {
    const solver::Particles none;
    solver::FrameView view;  // slope angle 0, board at the origin unturned: the global frame is the body's
    view.particles = &none;
    view.shape = &shape;
    view.flex = flex;
    {
        service::VtkWriter writer(dir);
        writer.write(view);
    }
    return outline_points(file_text(dir + "/frame_0000.vtp"));
}

TEST(VtkWriter, FlexibleBoardsOutlineFollowsTheBeam) {
    solver::BoardDesign d;
    d.flex.flexible = true;
    const solver::BoardShape shape(d);
    solver::flex::FlexBody body = solver::flex::flex_at_rest(solver::flex::make_flex_model(d, 2e-5));
    TempDir dir;
    const auto rigid = write_frame(dir.file("rigid"), shape, nullptr);
    EXPECT_EQ(write_frame(dir.file("rest"), shape, &body), rigid);
    EXPECT_EQ(file_text(dir.file("rest") + "/frame_0000.vtp"), file_text(dir.file("rigid") + "/frame_0000.vtp"));

    // w(x) = a x^2, exact in the Hermite elements; no twist, so z' = z + w
    const double a_1_m = 0.04;
    const auto& s = body.model->system;
    for (int i = 0; i < s.nodes(); ++i) {
        body.beam.u[s.deflection_dof(i)] = a_1_m * s.node_x_m[i] * s.node_x_m[i];
        body.beam.u[s.slope_dof(i)] = 2 * a_1_m * s.node_x_m[i];
    }
    const auto bent = write_frame(dir.file("bent"), shape, &body);
    ASSERT_EQ(bent.size(), rigid.size());
    ASSERT_GT(rigid.size(), 100u);
    for (std::size_t k = 0; k < rigid.size(); ++k) {
        const double x = rigid[k].x();
        // the file's six significant digits: 1e-7 m on heights of centimetres
        EXPECT_NEAR(bent[k].z() - rigid[k].z(), a_1_m * x * x, 2e-7) << "point " << k << " at x = " << x;
        EXPECT_NEAR(bent[k].x() - rigid[k].x(), -2 * a_1_m * x * rigid[k].z(), 2e-6) << "point " << k;  // the tilt
        EXPECT_EQ(bent[k].y(), rigid[k].y()) << "point " << k;
    }
}

}  // namespace
}  // namespace snowdem::test
