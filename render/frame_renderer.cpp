#include "frame_renderer.h"

#include "board_mesh.h"
#include "colormap.h"
#include "gl.h"
#include "gl_context.h"
#include "gl_resources.h"
#include "overlay.h"
#include "shaders.h"
#include "solver/board_shape.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace snowdem::render {

namespace {

/// One sphere for the GPU: 20 bytes.
struct SphereInstance {
    float x, y, z, radius;        ///< slope frame (m)
    std::uint8_t colour[4];       ///< RGBA8
};

/// One mesh vertex: 28 bytes.
struct MeshVertex {
    float position[3];            ///< model frame (m)
    float normal[3];
    std::uint8_t colour[4];
};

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

/// Triangle soup with face normals and per-face colours.
std::vector<MeshVertex> board_vertices(const solver::BoardShape& shape) {
    const TriangleMesh mesh = make_board_mesh(shape);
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
                const double x = 0.5 * (std::min({a.x(), b.x(), c.x()}) + std::max({a.x(), b.x(), c.x()}));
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

void bind_mesh_layout() {
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<void*>(offsetof(MeshVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(MeshVertex), reinterpret_cast<void*>(offsetof(MeshVertex, colour)));
}

bool same_geometry(const solver::BoardDesign& a, const solver::BoardDesign& b) {
    return a.length_m == b.length_m && a.width_m == b.width_m && a.effective_edge_m == b.effective_edge_m &&
           a.sidecut_radius_m == b.sidecut_radius_m && a.thickness_m == b.thickness_m &&
           a.kick_height_m == b.kick_height_m;
}

}  // namespace

/// Everything that needs the GL context. Members after `context` are GL objects:
/// destroyed first, while the context is made current by ~Gl.
struct FrameRenderer::Gl {
    GlContext context;
    ShaderProgram spheres{"spheres", shaders::kSphereVertex, shaders::kSphereFragment};
    ShaderProgram meshes{"meshes", shaders::kMeshVertex, shaders::kMeshFragment};
    GlVertexArray sphere_vao = make_vertex_array();
    GlBuffer corner_vbo = make_buffer();
    GlBuffer instance_vbo = make_buffer();
    GlVertexArray board_vao = make_vertex_array();
    GlBuffer board_vbo = make_buffer();
    GlVertexArray slope_vao = make_vertex_array();
    GlBuffer slope_vbo = make_buffer();
    int board_vertex_count = 0;
    bool have_board = false;
    solver::BoardDesign board_design;    ///< geometry now in board_vbo
    std::vector<SphereInstance> scratch;  ///< reused instance data

    Gl(int width, int height) : context(width, height) {
        // Sphere corners (per vertex) and instances (per sphere).
        glBindVertexArray(sphere_vao.id());
        const float corners[] = {-1, -1, 1, -1, -1, 1, 1, 1};
        glBindBuffer(GL_ARRAY_BUFFER, corner_vbo.id());
        glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
        glBindBuffer(GL_ARRAY_BUFFER, instance_vbo.id());
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(SphereInstance), nullptr);
        glVertexAttribDivisor(1, 1);
        glEnableVertexAttribArray(2);
        glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(SphereInstance),
                              reinterpret_cast<void*>(offsetof(SphereInstance, colour)));
        glVertexAttribDivisor(2, 1);

        glBindVertexArray(board_vao.id());
        glBindBuffer(GL_ARRAY_BUFFER, board_vbo.id());
        bind_mesh_layout();
        glBindVertexArray(slope_vao.id());
        glBindBuffer(GL_ARRAY_BUFFER, slope_vbo.id());
        bind_mesh_layout();
        glBindVertexArray(0);
    }
    ~Gl() {
        try {
            context.make_current();
        } catch (...) {
            // nothing sensible to do in a destructor; the context is freed anyway
        }
    }

    void upload_board(const solver::BoardShape& shape) {
        if (have_board && same_geometry(board_design, shape.design())) return;
        const std::vector<MeshVertex> v = board_vertices(shape);
        glBindBuffer(GL_ARRAY_BUFFER, board_vbo.id());
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(MeshVertex)), v.data(), GL_STATIC_DRAW);
        board_vertex_count = int(v.size());
        board_design = shape.design();
        have_board = true;
    }
};

FrameRenderer::FrameRenderer(const FrameRendererSettings& settings)
    : settings_(settings), gl_(std::make_unique<Gl>(settings.width, settings.height)) {}

FrameRenderer::~FrameRenderer() = default;
FrameRenderer::FrameRenderer(FrameRenderer&&) noexcept = default;
FrameRenderer& FrameRenderer::operator=(FrameRenderer&&) noexcept = default;

std::string FrameRenderer::gl_renderer() const {
    gl_->context.make_current();
    return gl_->context.renderer();
}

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
    gl.context.make_current();
    const Camera cam = camera(view);
    const int ortho = cam.orthographic ? 1 : 0;
    const Eigen::Vector3f light_eye = (cam.view.topLeftCorner<3, 3>() * kLightSlope).normalized();

    glViewport(0, 0, settings_.width, settings_.height);
    const Rgba& bg = settings_.background;
    glClearColor(bg[0] / 255.f, bg[1] / 255.f, bg[2] / 255.f, 1.f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);

    // slope and board
    gl.meshes.use();
    gl.meshes.set("view", cam.view);
    gl.meshes.set("projection", cam.projection);
    gl.meshes.set("light_eye", light_eye);
    gl.meshes.set("ortho", ortho);
    gl.meshes.set("grid_m", float(settings_.grid_m));
    {
        const std::vector<MeshVertex> slope = slope_vertices(view, settings_.slope_margin_m);
        glBindVertexArray(gl.slope_vao.id());
        glBindBuffer(GL_ARRAY_BUFFER, gl.slope_vbo.id());
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(slope.size() * sizeof(MeshVertex)), slope.data(), GL_STREAM_DRAW);
        gl.meshes.set("model", Eigen::Matrix4f(Eigen::Matrix4f::Identity()));
        gl.meshes.set("grid", settings_.grid_m > 0 ? 1 : 0);
        glDrawArrays(GL_TRIANGLES, 0, GLsizei(slope.size()));
    }
    if (view.shape) {
        gl.upload_board(*view.shape);
        const Eigen::Affine3d model = Eigen::Translation3d(view.board_position_m) * view.board_attitude.normalized();
        gl.meshes.set("model", Eigen::Matrix4f(model.matrix().cast<float>()));
        gl.meshes.set("grid", 0);
        glBindVertexArray(gl.board_vao.id());
        glDrawArrays(GL_TRIANGLES, 0, gl.board_vertex_count);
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
                const double* s = &p.settled_position_m[3 * i];
                d = std::sqrt((x[0] - s[0]) * (x[0] - s[0]) + (x[1] - s[1]) * (x[1] - s[1]) + (x[2] - s[2]) * (x[2] - s[2]));
            }
            SphereInstance& out = gl.scratch[drawn++];
            out.x = float(x[0]), out.y = float(x[1]), out.z = float(x[2]), out.radius = float(p.radius_m[i]);
            const Rgba c = displacement_colour(d, settings_.displacement_full_scale_m);
            std::memcpy(out.colour, c.data(), 4);
        }
        gl.spheres.use();
        gl.spheres.set("view", cam.view);
        gl.spheres.set("projection", cam.projection);
        gl.spheres.set("light_eye", light_eye);
        gl.spheres.set("ortho", ortho);
        glBindVertexArray(gl.sphere_vao.id());
        glBindBuffer(GL_ARRAY_BUFFER, gl.instance_vbo.id());
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(drawn * sizeof(SphereInstance)), gl.scratch.data(), GL_STREAM_DRAW);
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(drawn));
    }
    glBindVertexArray(0);
    glFinish();
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
        char msg[64];
        std::snprintf(msg, sizeof msg, "GL error 0x%04x while rendering a frame", e);
        throw std::runtime_error(msg);
    }

    Image image = image_from_bottom_up(gl.context.pixels(), settings_.width, settings_.height);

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
        const int below = draw_info_panel(image, lines, s);
        if (view.shape) draw_edge_gauge(image, 8 * s, below + 4 * s, edge_angle_rad(view), s);
    }
    return image;
}

void FrameRenderer::render_png(const solver::FrameView& view, const std::filesystem::path& path) {
    write_png(render(view), path);
}

}  // namespace snowdem::render
