#pragma once
// An off-screen OpenGL 3.3 core context on OSMesa (llvmpipe), current in the
// thread that made it. No display, no libGL: every gl* call resolves to
// libOSMesa (linking libGL beside it gives black images, with no error).
// Part of libsnowdem_gl.so; the rest of snowdem reaches it through GlBackend.
#include <cstdint>
#include <string>
#include <vector>

struct osmesa_context;  // OSMesaContext without <GL/osmesa.h> in this header

namespace snowdem::render {

/// RAII OSMesa context with its own RGBA colour buffer and a 24-bit depth buffer.
/// Move-only. llvmpipe reads LP_NUM_THREADS when the first context is made,
/// so set it before constructing one.
class GlContext {
public:
    /// Creates a GL >= 3.3 core context of width x height pixels and makes it
    /// current in the calling thread. Throws std::runtime_error on failure.
    GlContext(int width, int height);
    ~GlContext();
    GlContext(GlContext&& other) noexcept;
    GlContext& operator=(GlContext&& other) noexcept;
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    /// Makes this context current in the calling thread (cheap; call it before
    /// drawing if another context may have been made current since).
    void make_current();
    int width() const { return width_; }
    int height() const { return height_; }
    /// The colour buffer, (height x width x 4) RGBA8, rows bottom-up as GL writes them.
    /// Valid after glFinish().
    const std::uint8_t* pixels() const { return buffer_.data(); }
    /// "llvmpipe (LLVM 15.0.6, 256 bits)" and the like.
    std::string renderer() const;
    /// GL_VERSION string of the context.
    std::string version() const;

private:
    void release() noexcept;

    osmesa_context* context_ = nullptr;
    std::vector<std::uint8_t> buffer_;  ///< (height x width x 4) colour buffer
    int width_ = 0, height_ = 0;
};

}  // namespace snowdem::render
