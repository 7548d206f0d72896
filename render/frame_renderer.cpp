#include "frame_renderer.h"

#include "board_mesh.h"
#include "colormap.h"
#include "gl_backend.h"
#include "gl_module.h"
#include "overlay.h"
#include "solver/board_shape.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>
#include <span>
#include <vector>

namespace snowdem::render {

namespace {

/// Toward the light, slope frame: above, a little uphill and to the left, so
/// that the groove's walls are shaded differently.
const Eigen::Vector3f kLightSlope = Eigen::Vector3f(-0.30f, 0.45f, 1.0f).normalized();

constexpr Rgba kSlopeColour{196, 204, 216, 255};  // packed snow around the bed
constexpr Rgba kBedFloorColour{92, 104, 124, 255};  // under the loose snow: gaps read as depth

void put(MeshVertex& v, const Eigen::Vector3f& p, const Eigen::Vector3f& n, const Rgba& c) {
    std::memcpy(v.position, p.data(), sizeof v.position);
    std::memcpy(v.normal, n.data(), sizeof v.normal);
    std::memcpy(v.colour, c.data(), 4);
}

/// Triangle soup with face normals and per-face colours; bent by `flex`
/// where given (the colours stay those of the unbent stations).
std::vector<MeshVertex> board_vertices(const solver::BoardShape& shape, const solver::flex::FlexBody* flex) {
    const TriangleMesh unbent = make_board_mesh(shape);
    const TriangleMesh mesh = flex ? bend_board_mesh(unbent, *flex) : unbent;
    const double half_edge = shape.design().effective_edge_m / 2;
    std::vector<MeshVertex> out(3 * mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        const Eigen::Vector3f& a = mesh.vertices[tri[0]];
        const Eigen::Vector3f& b = mesh.vertices[tri[1]];
        const Eigen::Vector3f& c = mesh.vertices[tri[2]];
        const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
        Rgba colour = kBoardEdgeColour;
        switch (mesh.faces[t]) {
            case BoardFace::kTop: {
                // The nose beyond its contact point in a lighter colour (the heading reads at a
                // glance) and two darker stance bands (the top's plane reads in perspective).
                // mid x of the quad between two stations: both its triangles get the same colour
                const Eigen::Vector3f &ua = unbent.vertices[tri[0]], &ub = unbent.vertices[tri[1]],
                                      &uc = unbent.vertices[tri[2]];
                const double x = 0.5 * (std::min({ua.x(), ub.x(), uc.x()}) + std::max({ua.x(), ub.x(), uc.x()}));
                const bool stance = std::abs(std::abs(x) - 0.27 * shape.design().length_m / 1.5) < 0.05;
                colour = x > half_edge ? kBoardNoseColour : stance ? kBoardStanceColour : kBoardTopColour;
                break;
            }
            case BoardFace::kBase: colour = kBoardBaseColour; break;
            case BoardFace::kSide:
            case BoardFace::kCap: colour = kBoardEdgeColour; break;
        }
        for (int k = 0; k < 3; ++k) put(out[3 * t + k], mesh.vertices[tri[k]], n, colour);
    }
    return out;
}

/// Two axis-aligned rectangles at the slope: the wide slope and the bed's floor.
std::vector<MeshVertex> slope_vertices(const solver::FrameView& view, double margin_m) {
    std::vector<MeshVertex> out;
    const Eigen::Vector3f n = Eigen::Vector3f::UnitZ();
    auto rect = [&](double x0, double x1, double y0, double y1, double z, const Rgba& c) {
        const Eigen::Vector3f p00{float(x0), float(y0), float(z)}, p10{float(x1), float(y0), float(z)},
            p11{float(x1), float(y1), float(z)}, p01{float(x0), float(y1), float(z)};
        for (const Eigen::Vector3f* p : {&p00, &p10, &p11, &p00, &p11, &p01}) put(out.emplace_back(), *p, n, c);
    };
    const double w = view.bed_width_m / 2;
    rect(-margin_m, view.bed_length_m + margin_m, -w - margin_m, w + margin_m, 0.0, kSlopeColour);
    rect(0, view.bed_length_m, -w, w, 0.001, kBedFloorColour);  // 1 mm up: no depth fight
    return out;
}

bool same_geometry(const solver::BoardDesign& a, const solver::BoardDesign& b) {
    return a.length_m == b.length_m && a.width_m == b.width_m && a.effective_edge_m == b.effective_edge_m &&
           a.sidecut_radius_m == b.sidecut_radius_m && a.thickness_m == b.thickness_m &&
           a.kick_height_m == b.kick_height_m;
}

}  // namespace

/// The GL backend (libsnowdem_gl.so) and what the renderer last gave it.
struct FrameRenderer::Gl {
    std::unique_ptr<GlBackend> backend;
    bool have_board = false;
    solver::BoardDesign board_design;     ///< geometry the backend holds
    std::vector<SphereInstance> scratch;  ///< reused instance data

    Gl(int width, int height) : backend(make_gl_backend(width, height)) {}

    void upload_board(const solver::BoardShape& shape, const solver::flex::FlexBody* flex) {
        if (flex) {  // a bent board changes every frame: nothing to keep
            backend->set_board(board_vertices(shape, flex));
            have_board = false;
            return;
        }
        if (have_board && same_geometry(board_design, shape.design())) return;
        backend->set_board(board_vertices(shape, nullptr));
        board_design = shape.design();
        have_board = true;
    }
};

FrameRenderer::FrameRenderer(const FrameRendererSettings& settings)
    : settings_(settings), gl_(std::make_unique<Gl>(settings.width, settings.height)) {}

FrameRenderer::~FrameRenderer() = default;
FrameRenderer::FrameRenderer(FrameRenderer&&) noexcept = default;
FrameRenderer& FrameRenderer::operator=(FrameRenderer&&) noexcept = default;

std::string FrameRenderer::gl_renderer() const { return gl_->backend->renderer(); }

Camera FrameRenderer::camera(const solver::FrameView& view) const {
    return settings_.view == ViewMode::kTop ? top_camera(view, settings_.top, settings_.width, settings_.height)
                                            : chase_camera(view, settings_.chase, settings_.width, settings_.height);
}

double edge_angle_rad(const solver::FrameView& view) {
    const Eigen::Vector3d y = view.board_attitude * Eigen::Vector3d::UnitY();
    return std::asin(std::clamp(-y.z(), -1.0, 1.0));
}

Image FrameRenderer::render(const solver::FrameView& view) {
    Gl& gl = *gl_;
    const Camera cam = camera(view);
    GlScene scene;
    scene.view = cam.view;
    scene.projection = cam.projection;
    scene.light_eye = (cam.view.topLeftCorner<3, 3>() * kLightSlope).normalized();
    scene.orthographic = cam.orthographic;
    scene.background = settings_.background;
    scene.grid_m = settings_.grid_m > 0 ? float(settings_.grid_m) : 0.f;

    // slope and board
    const std::vector<MeshVertex> slope = slope_vertices(view, settings_.slope_margin_m);
    scene.slope = slope;
    if (view.shape) {
        gl.upload_board(*view.shape, view.flex);
        const Eigen::Affine3d model = Eigen::Translation3d(view.board_position_m) * view.board_attitude.normalized();
        scene.board = true;
        scene.board_model = model.matrix().cast<float>();
    }

    // snow
    std::size_t drawn = 0;
    if (view.particles && view.particles->size() > 0) {
        const solver::Particles& p = *view.particles;
        const std::size_t n = p.size();
        const bool have_settled = p.settled_position_m.size() == 3 * n;
        gl.scratch.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            if (p.flag[i] == solver::kLost) continue;
            const double* x = &p.position_m[3 * i];
            double d = 0;
            if (have_settled) {
                const float* s = &p.settled_position_m[3 * i];
                d = std::sqrt((x[0] - s[0]) * (x[0] - s[0]) + (x[1] - s[1]) * (x[1] - s[1]) + (x[2] - s[2]) * (x[2] - s[2]));
            }
            SphereInstance& out = gl.scratch[drawn++];
            out.x = float(x[0]), out.y = float(x[1]), out.z = float(x[2]), out.radius = float(p.radius_m[i]);
            const Rgba c = displacement_colour(d, settings_.displacement_full_scale_m);
            std::memcpy(out.colour, c.data(), 4);
        }
        scene.spheres = std::span<const SphereInstance>(gl.scratch.data(), drawn);
    }
    Image image = image_from_bottom_up(gl.backend->draw(scene), settings_.width, settings_.height);

    // annotations
    const int s = settings_.text_scale > 0 ? settings_.text_scale : std::clamp(settings_.height / 360, 1, 4);
    if (settings_.legend) draw_displacement_legend(image, settings_.displacement_full_scale_m, s);
    if (settings_.info) {
        std::vector<std::string> lines;
        char buf[160];
        const std::string label = !settings_.label.empty() ? settings_.label
                                  : view.shape             ? view.shape->design().name
                                                           : std::string("board");
        std::snprintf(buf, sizeof buf, "%s   t = %.3f s", label.c_str(), view.t_s);
        lines.emplace_back(buf);
        const Eigen::Vector3d h = board_heading(view);
        std::snprintf(buf, sizeof buf, "edge angle %+.1f deg   heading %+.1f deg", edge_angle_rad(view) * 180 / std::numbers::pi + 0.0,
                      std::atan2(h.y(), h.x()) * 180 / std::numbers::pi + 0.0);  // + 0.0: no "-0.0"
        lines.emplace_back(buf);
        std::snprintf(buf, sizeof buf, "board x %.2f m  y %+.3f m (slope)", view.board_position_m.x(), view.board_position_m.y());
        lines.emplace_back(buf);
        std::snprintf(buf, sizeof buf, "%zu particles, %s view", drawn, cam.orthographic ? "top" : "chase");
        lines.emplace_back(buf);
        if (view.flex) {  // the time series' bend_m and twist_deg
            const solver::flex::BoardBend bend = solver::flex::board_bend(*view.flex);
            std::snprintf(buf, sizeof buf, "bend %+.1f mm   twist %+.2f deg", bend.centre_deflection_m * 1000 + 0.0,
                          bend.twist_rad * 180 / std::numbers::pi + 0.0);
            lines.emplace_back(buf);
        }
        const int below = draw_info_panel(image, lines, s);
        if (view.shape) draw_edge_gauge(image, 8 * s, below + 4 * s, edge_angle_rad(view), s);
    }
    return image;
}

void FrameRenderer::render_png(const solver::FrameView& view, const std::filesystem::path& path) {
    write_png(render(view), path);
}

}  // namespace snowdem::render
