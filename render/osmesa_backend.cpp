// libsnowdem_gl.so: the GlBackend on an OSMesa context, and the module's one
// exported symbol that makes it. Built with hidden visibility; only
// snowdem_gl_create_backend_v1 is seen by dlsym().
#include "gl.h"
#include "gl_backend.h"
#include "gl_context.h"
#include "gl_resources.h"
#include "shaders.h"

#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <type_traits>

namespace snowdem::render {

namespace {

void bind_mesh_layout() {
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<void*>(offsetof(MeshVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(MeshVertex), reinterpret_cast<void*>(offsetof(MeshVertex, colour)));
}

/// Members after `context_` are GL objects: destroyed first, while the
/// destructor has made the context current.
class OsmesaBackend final : public GlBackend {
public:
    OsmesaBackend(int width, int height) : context_(width, height) {
        // Sphere corners (per vertex) and instances (per sphere).
        glBindVertexArray(sphere_vao_.id());
        const float corners[] = {-1, -1, 1, -1, -1, 1, 1, 1};
        glBindBuffer(GL_ARRAY_BUFFER, corner_vbo_.id());
        glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
        glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_.id());
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(SphereInstance), nullptr);
        glVertexAttribDivisor(1, 1);
        glEnableVertexAttribArray(2);
        glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(SphereInstance),
                              reinterpret_cast<void*>(offsetof(SphereInstance, colour)));
        glVertexAttribDivisor(2, 1);

        glBindVertexArray(board_vao_.id());
        glBindBuffer(GL_ARRAY_BUFFER, board_vbo_.id());
        bind_mesh_layout();
        glBindVertexArray(slope_vao_.id());
        glBindBuffer(GL_ARRAY_BUFFER, slope_vbo_.id());
        bind_mesh_layout();
        glBindVertexArray(0);
    }

    ~OsmesaBackend() override {
        try {
            context_.make_current();
        } catch (...) {
            // nothing sensible to do in a destructor; the context is freed anyway
        }
    }

    void set_board(std::span<const MeshVertex> triangles) override {
        context_.make_current();
        glBindBuffer(GL_ARRAY_BUFFER, board_vbo_.id());
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(triangles.size_bytes()), triangles.data(), GL_STATIC_DRAW);
        board_vertex_count_ = GLsizei(triangles.size());
    }

    const std::uint8_t* draw(const GlScene& scene) override {
        context_.make_current();
        const int ortho = scene.orthographic ? 1 : 0;
        glViewport(0, 0, context_.width(), context_.height());
        const Rgba& bg = scene.background;
        glClearColor(bg[0] / 255.f, bg[1] / 255.f, bg[2] / 255.f, 1.f);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDisable(GL_CULL_FACE);

        // slope and board
        meshes_.use();
        meshes_.set("view", scene.view);
        meshes_.set("projection", scene.projection);
        meshes_.set("light_eye", scene.light_eye);
        meshes_.set("ortho", ortho);
        meshes_.set("grid_m", scene.grid_m);
        glBindVertexArray(slope_vao_.id());
        glBindBuffer(GL_ARRAY_BUFFER, slope_vbo_.id());
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(scene.slope.size_bytes()), scene.slope.data(), GL_STREAM_DRAW);
        meshes_.set("model", Eigen::Matrix4f(Eigen::Matrix4f::Identity()));
        meshes_.set("grid", scene.grid_m > 0 ? 1 : 0);
        glDrawArrays(GL_TRIANGLES, 0, GLsizei(scene.slope.size()));
        if (scene.board) {
            meshes_.set("model", scene.board_model);
            meshes_.set("grid", 0);
            glBindVertexArray(board_vao_.id());
            glDrawArrays(GL_TRIANGLES, 0, board_vertex_count_);
        }

        // snow
        if (!scene.spheres.empty()) {
            spheres_.use();
            spheres_.set("view", scene.view);
            spheres_.set("projection", scene.projection);
            spheres_.set("light_eye", scene.light_eye);
            spheres_.set("ortho", ortho);
            glBindVertexArray(sphere_vao_.id());
            glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_.id());
            glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(scene.spheres.size_bytes()), scene.spheres.data(), GL_STREAM_DRAW);
            glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(scene.spheres.size()));
        }
        glBindVertexArray(0);
        glFinish();
        if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
            char msg[64];
            std::snprintf(msg, sizeof msg, "GL error 0x%04x while rendering a frame", e);
            throw std::runtime_error(msg);
        }
        return context_.pixels();
    }

    std::string renderer() override {
        context_.make_current();
        return context_.renderer();
    }

private:
    GlContext context_;
    ShaderProgram spheres_{"spheres", shaders::kSphereVertex, shaders::kSphereFragment};
    ShaderProgram meshes_{"meshes", shaders::kMeshVertex, shaders::kMeshFragment};
    GlVertexArray sphere_vao_ = make_vertex_array();
    GlBuffer corner_vbo_ = make_buffer();
    GlBuffer instance_vbo_ = make_buffer();
    GlVertexArray board_vao_ = make_vertex_array();
    GlBuffer board_vbo_ = make_buffer();
    GlVertexArray slope_vao_ = make_vertex_array();
    GlBuffer slope_vbo_ = make_buffer();
    GLsizei board_vertex_count_ = 0;
};

}  // namespace

}  // namespace snowdem::render

/// The name must match kGlBackendFactorySymbol (gl_backend.h); the signature, GlBackendFactory.
extern "C" __attribute__((visibility("default"))) snowdem::render::GlBackend* snowdem_gl_create_backend_v1(int width,
                                                                                                         int height) {
    return new snowdem::render::OsmesaBackend(width, height);
}
static_assert(std::is_same_v<decltype(snowdem_gl_create_backend_v1), snowdem::render::GlBackendFactory>);
