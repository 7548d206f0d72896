#include "board_stl.h"

#include "board_mesh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace snowdem::render {

namespace {

void put_floats(std::ofstream& out, const Eigen::Vector3f& v) {
    // STL is little-endian IEEE 754, as is every machine we build on.
    out.write(reinterpret_cast<const char*>(v.data()), 3 * sizeof(float));
}

// The mesh as binary STL with `text` in its 80-byte header.
void write_mesh_stl(const TriangleMesh& mesh, const std::string& text, const std::filesystem::path& path) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open " + path.string() + " for writing");

    char header[80] = {};
    std::memcpy(header, text.data(), std::min(text.size(), sizeof(header)));
    out.write(header, sizeof(header));
    const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
    out.write(reinterpret_cast<const char*>(&count), sizeof(count));

    constexpr float kMm = 1000.0f;
    for (const auto& tri : mesh.triangles) {
        const Eigen::Vector3f a = mesh.vertices[tri[0]] * kMm, b = mesh.vertices[tri[1]] * kMm,
                              c = mesh.vertices[tri[2]] * kMm;
        Eigen::Vector3f n = (b - a).cross(c - a);
        n = n.norm() > 0 ? Eigen::Vector3f(n.normalized()) : Eigen::Vector3f::Zero();
        put_floats(out, n);
        put_floats(out, a);
        put_floats(out, b);
        put_floats(out, c);
        const std::uint16_t attribute = 0;
        out.write(reinterpret_cast<const char*>(&attribute), sizeof(attribute));
    }
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

void write_board_stl(const solver::BoardShape& shape, const std::filesystem::path& path) {
    write_mesh_stl(make_board_mesh(shape),
                   "snowdem board '" + shape.design().name + "' units mm, body frame x nose y left z up", path);
}

void write_bent_board_stl(const solver::BoardShape& shape, const solver::flex::FlexBody& flex,
                          const std::filesystem::path& path) {
    write_mesh_stl(bend_board_mesh(make_board_mesh(shape), flex),
                   "snowdem board '" + shape.design().name + "' bent, units mm, body frame x nose y left z up", path);
}

}  // namespace snowdem::render
