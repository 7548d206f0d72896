#pragma once
// RAII owners of GL objects (buffers, vertex arrays, shader programs). They
// must be destroyed while their context is current: keep them as members
// declared after the GlContext that owns them.
#include <Eigen/Core>

#include <string>
#include <utility>

namespace snowdem::render {

namespace detail {
void delete_buffer(unsigned id);
void delete_vertex_array(unsigned id);
void delete_program(unsigned id);
}  // namespace detail

/// Move-only owner of one GL object name; `Delete` frees it.
template <void (*Delete)(unsigned)>
class GlHandle {
public:
    GlHandle() = default;
    explicit GlHandle(unsigned id) : id_(id) {}
    ~GlHandle() { reset(); }
    GlHandle(GlHandle&& o) noexcept : id_(std::exchange(o.id_, 0u)) {}
    GlHandle& operator=(GlHandle&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, 0u);
        }
        return *this;
    }
    GlHandle(const GlHandle&) = delete;
    GlHandle& operator=(const GlHandle&) = delete;

    unsigned id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_) Delete(id_);
        id_ = 0;
    }

private:
    unsigned id_ = 0;
};

using GlBuffer = GlHandle<detail::delete_buffer>;
using GlVertexArray = GlHandle<detail::delete_vertex_array>;

GlBuffer make_buffer();
GlVertexArray make_vertex_array();

/// A linked vertex + fragment program; throws std::runtime_error with the
/// compiler's log when either stage fails.
class ShaderProgram {
public:
    ShaderProgram(const char* name, const char* vertex_source, const char* fragment_source);
    void use() const;
    void set(const char* uniform, const Eigen::Matrix4f& m) const;
    void set(const char* uniform, const Eigen::Vector3f& v) const;
    void set(const char* uniform, float v) const;
    void set(const char* uniform, int v) const;

private:
    GlHandle<detail::delete_program> program_;
};

}  // namespace snowdem::render
