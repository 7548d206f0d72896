#include "gl_context.h"

#include "gl.h"

#include <stdexcept>
#include <utility>

namespace snowdem::render {

GlContext::GlContext(int width, int height) : width_(width), height_(height) {
    if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
        throw std::invalid_argument("GlContext: width and height must be in 1..8192, got " +
                                    std::to_string(width) + "x" + std::to_string(height));
    const int attributes[] = {
        OSMESA_FORMAT, OSMESA_RGBA,
        OSMESA_DEPTH_BITS, 24,
        OSMESA_STENCIL_BITS, 0,
        OSMESA_ACCUM_BITS, 0,
        OSMESA_PROFILE, OSMESA_CORE_PROFILE,
        OSMESA_CONTEXT_MAJOR_VERSION, 3,
        OSMESA_CONTEXT_MINOR_VERSION, 3,
        0,
    };
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_) throw std::runtime_error("OSMesaCreateContextAttribs failed (GL 3.3 core)");
    buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
    make_current();
}

GlContext::~GlContext() { release(); }

GlContext::GlContext(GlContext&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)),
      buffer_(std::move(other.buffer_)),
      width_(other.width_),
      height_(other.height_) {}

GlContext& GlContext::operator=(GlContext&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        buffer_ = std::move(other.buffer_);
        width_ = other.width_;
        height_ = other.height_;
    }
    return *this;
}

void GlContext::release() noexcept {
    if (!context_) return;
    if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
    context_ = nullptr;
}

void GlContext::make_current() {
    if (!context_) throw std::logic_error("GlContext: use after move");
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
        throw std::runtime_error("OSMesaMakeCurrent failed");
}

std::string GlContext::renderer() const {
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return s ? s : "";
}

std::string GlContext::version() const {
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return s ? s : "";
}

}  // namespace snowdem::render
