#include "service/export/vtk_writer.h"

#include "solver/board_shape.h"
#include "solver/flex/bent_board.h"
#include "solver/flex/flex_body.h"
#include "solver/recorder.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace snowdem::service {

VtkWriter::VtkWriter(std::string directory) : directory_(std::move(directory)) {
    std::filesystem::create_directories(directory_);
}

VtkWriter::~VtkWriter() { write_index(); }

void VtkWriter::write(const solver::FrameView& v) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04zu.vtp", frames_.size());
    const auto& p = *v.particles;
    const Eigen::Quaterniond g = solver::slope_to_global(v.slope_angle_rad);
    std::vector<std::size_t> live;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.flag[i] != solver::kLost) live.push_back(i);
    // board outline: the planform at the base, bent as the beam is, global frame
    std::vector<Eigen::Vector3d> outline;
    const auto& d = v.shape->design();
    const int m = 64;
    for (int side = 0; side < 2; ++side)
        for (int k = 0; k <= m; ++k) {
            const double x = (side ? 1 : -1) * (-d.length_m / 2 + d.length_m * k / m);
            const double y = (side ? -1 : 1) * v.shape->half_width(x);
            const Eigen::Vector3d unbent(x, y, -d.thickness_m / 2 + v.shape->kick(x));
            const Eigen::Vector3d body =
                v.flex ? solver::flex::bent_point(v.flex->model->system, v.flex->beam.u, unbent) : unbent;
            outline.push_back(g * (v.board_position_m + v.board_attitude * body));
        }
    std::ofstream out(directory_ + "/" + name);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "<PolyData>\n<Piece NumberOfPoints=\"" << live.size() + outline.size() << "\" NumberOfVerts=\""
        << live.size() << "\" NumberOfLines=\"1\">\n<PointData Scalars=\"radius_m\">\n"
        << "<DataArray type=\"Float64\" Name=\"radius_m\" format=\"ascii\">\n";
    for (std::size_t i : live) out << p.radius_m[i] << '\n';
    for (std::size_t k = 0; k < outline.size(); ++k) out << "0\n";
    out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"displacement_m\" format=\"ascii\">\n";
    for (std::size_t i : live) {
        double d2 = 0;
        for (int c = 0; c < 3; ++c) {
            const double dx = p.position_m[3 * i + c] - p.settled_position_m[3 * i + c];
            d2 += dx * dx;
        }
        out << std::sqrt(d2) << '\n';
    }
    for (std::size_t k = 0; k < outline.size(); ++k) out << "0\n";
    out << "</DataArray>\n</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t i : live) {
        const Eigen::Vector3d x = g * Eigen::Vector3d(p.position_m[3 * i], p.position_m[3 * i + 1], p.position_m[3 * i + 2]);
        out << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
    }
    for (const auto& x : outline) out << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
    out << "</DataArray>\n</Points>\n<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < live.size(); ++k) out << k << '\n';
    out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < live.size(); ++k) out << k + 1 << '\n';
    out << "</DataArray>\n</Verts>\n<Lines>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < outline.size(); ++k) out << live.size() + k << '\n';
    out << live.size() << '\n';
    out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n"
        << outline.size() + 1 << "\n</DataArray>\n</Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    frames_.emplace_back(v.t_s, name);
    write_index();
}

void VtkWriter::write_index() const {
    std::ofstream out(directory_ + "/frames.pvd");
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const auto& [t, file] : frames_) out << "<DataSet timestep=\"" << t << "\" file=\"" << file << "\"/>\n";
    out << "</Collection>\n</VTKFile>\n";
}

}  // namespace snowdem::service
