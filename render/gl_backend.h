#pragma once
// The boundary between snowdem and libsnowdem_gl.so, the one library that calls
// GL and links libOSMesa (and through it libLLVM, ~43 MiB resident). This
// header includes no GL: the frame renderer fills a GlScene on the CPU and the
// module only draws it. The module is loaded on the first frame
// (gl_module.h), so processes that render nothing never map OSMesa.
//
// Not a stable ABI: the module is built in the same tree, by the same compiler,
// as the binary that loads it. Change kGlBackendFactorySymbol's version when
// anything here changes, so a stale module is refused by name.
#include "image.h"

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <string>

namespace snowdem::render {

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

/// One frame's draw calls. The spans must stay valid during GlBackend::draw().
struct GlScene {
    Eigen::Matrix4f view = Eigen::Matrix4f::Identity();        ///< slope frame -> eye
    Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();  ///< eye -> clip
    Eigen::Vector3f light_eye = Eigen::Vector3f::UnitZ();      ///< toward the light, eye frame, unit
    bool orthographic = false;
    Rgba background{0, 0, 0, 255};                ///< clear colour
    float grid_m = 0;                             ///< grid on the slope every grid_m (m); 0 = none
    std::span<const MeshVertex> slope;            ///< triangles, slope frame (model = identity)
    bool board = false;                           ///< draw the triangles of the last set_board()
    Eigen::Matrix4f board_model = Eigen::Matrix4f::Identity();  ///< board body frame -> slope frame
    std::span<const SphereInstance> spheres;
};

/// An OSMesa context of a fixed size with the renderer's shaders and buffers.
/// Its context is current in the thread that calls it; make one per thread.
/// Errors are std::runtime_error (only std exceptions cross the boundary).
class GlBackend {
public:
    virtual ~GlBackend() = default;
    /// Replaces the board's triangles (body frame); kept until the next call.
    virtual void set_board(std::span<const MeshVertex> triangles) = 0;
    /// Draws the scene and waits for it. Returns the (height x width x 4) RGBA8
    /// colour buffer, rows bottom-up, valid until the next call.
    virtual const std::uint8_t* draw(const GlScene& scene) = 0;
    /// GL_RENDERER of the context ("llvmpipe (LLVM 15.0.6, 256 bits)").
    virtual std::string renderer() = 0;
};

/// The module's one export: a new backend of width x height px (the caller
/// owns it). Throws std::runtime_error when no GL 3.3 core context can be made.
using GlBackendFactory = GlBackend*(int width, int height);
inline constexpr const char* kGlBackendFactorySymbol = "snowdem_gl_create_backend_v1";

}  // namespace snowdem::render
