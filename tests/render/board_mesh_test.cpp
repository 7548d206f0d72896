// The board mesh and its STL: the real planform from BoardShape, closed and
// consistently oriented.
#include "render/board_mesh.h"
#include "render/board_stl.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

namespace snowdem::render {
namespace {

solver::BoardShape r5_board() {
    solver::BoardDesign d;
    d.name = "R5";
    d.sidecut_radius_m = 5.0;
    return solver::BoardShape(d);
}

struct StlFile {
    std::string header;
    std::vector<std::array<Eigen::Vector3f, 3>> triangles;  // (mm)
};

StlFile read_binary_stl(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    StlFile f;
    char header[80];
    in.read(header, 80);
    f.header.assign(header, 80);
    std::uint32_t n = 0;
    in.read(reinterpret_cast<char*>(&n), 4);
    for (std::uint32_t t = 0; t < n && in; ++t) {
        float v[12];
        std::uint16_t attribute;
        in.read(reinterpret_cast<char*>(v), sizeof v);
        in.read(reinterpret_cast<char*>(&attribute), 2);
        f.triangles.push_back({Eigen::Vector3f(v[3], v[4], v[5]), Eigen::Vector3f(v[6], v[7], v[8]),
                               Eigen::Vector3f(v[9], v[10], v[11])});
    }
    EXPECT_EQ(f.triangles.size(), n);
    EXPECT_EQ(std::filesystem::file_size(path), 84u + 50u * n);
    return f;
}

using Key = std::tuple<float, float, float>;
Key key(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }

TEST(BoardMesh, TriangleCountFollowsTheStations) {
    const auto shape = r5_board();
    EXPECT_EQ(make_board_mesh(shape, 161).triangles.size(), 8u * 160u + 4u);
    EXPECT_EQ(make_board_mesh(shape, 11).triangles.size(), 8u * 10u + 4u);
}

TEST(BoardMesh, PlanformIsTheSolversShape) {
    const auto shape = r5_board();
    const TriangleMesh mesh = make_board_mesh(shape, 161);  // odd: a station at x = 0
    float waist = 0, max_half = 0, min_x = 0, max_x = 0;
    for (const auto& v : mesh.vertices) {
        if (std::abs(v.x()) < 1e-6f) waist = std::max(waist, v.y());
        max_half = std::max(max_half, v.y());
        min_x = std::min(min_x, v.x()), max_x = std::max(max_x, v.x());
    }
    EXPECT_NEAR(waist, shape.half_width(0.0), 1e-6);
    EXPECT_NEAR(2 * waist, shape.waist_width(), 1e-6);  // sidecut visible: narrower than 0.30 m
    EXPECT_LT(2 * waist, 0.30 - 0.05);
    EXPECT_NEAR(max_half, 0.15, 1e-3);
    EXPECT_NEAR(max_x, 0.75, 1e-3);
    EXPECT_NEAR(min_x, -0.75, 1e-3);
}

TEST(BoardStl, ClosedOrientedMeshWithTheBoardsVolume) {
    const auto shape = r5_board();
    const auto path = std::filesystem::temp_directory_path() / "snowdem_board_test.stl";
    write_board_stl(shape, path);
    const StlFile stl = read_binary_stl(path);
    EXPECT_EQ(stl.triangles.size(), 8u * 160u + 4u);
    EXPECT_NE(stl.header.find("units mm"), std::string::npos);

    // every directed edge once, and its reverse once: closed and consistently oriented
    std::map<std::pair<Key, Key>, int> directed;
    for (const auto& t : stl.triangles)
        for (int k = 0; k < 3; ++k) ++directed[{key(t[k]), key(t[(k + 1) % 3])}];
    for (const auto& [edge, count] : directed) {
        ASSERT_EQ(count, 1);
        ASSERT_EQ(directed.count({edge.second, edge.first}), 1u) << "open edge";
    }

    // divergence theorem: volume = sum over triangles of a . (b x c) / 6; > 0 means outward normals
    double volume_mm3 = 0;
    for (const auto& t : stl.triangles) volume_mm3 += t[0].cast<double>().dot(t[1].cast<double>().cross(t[2].cast<double>())) / 6;
    double area_m2 = 0;  // planform area by the midpoint rule on 4000 strips
    const int n = 4000;
    for (int i = 0; i < n; ++i) area_m2 += 2 * shape.half_width(-0.75 + 1.5 * (i + 0.5) / n) * 1.5 / n;
    EXPECT_NEAR(volume_mm3 * 1e-9, area_m2 * shape.design().thickness_m, 0.01 * area_m2 * shape.design().thickness_m);
    std::filesystem::remove(path);
}

TEST(BoardStl, UnwritablePathThrows) {
    // A path below a regular file cannot be created, even by root (ENOTDIR); a
    // fixed "/nonexistent-dir" is not: anything running as root may make it.
    const auto file = std::filesystem::temp_directory_path() / ("snowdem-stl-" + std::to_string(::getpid()));
    std::ofstream(file) << "a file, not a directory\n";
    EXPECT_THROW(write_board_stl(r5_board(), (file / "board.stl").string()), std::runtime_error);
    std::filesystem::remove(file);
}

}  // namespace
}  // namespace snowdem::render
