#pragma once
// Renders one solver::FrameView to an image: the slope with a 0.5 m grid, the
// snow as lit spheres coloured by displacement from the settled bed (so the
// groove shows), the board as a mesh of its real planform, a legend and a panel
// of numbers. Off-screen on OSMesa; the GL context lives in the renderer and is
// current in the thread that calls render(). The GL half is libsnowdem_gl.so
// (gl_backend.h), loaded by the first renderer made (gl_module.h).
#include "camera.h"
#include "image.h"
#include "solver/observer.h"

#include <filesystem>
#include <memory>
#include <string>

namespace snowdem::render {

enum class ViewMode {
    kChase,  ///< perspective, behind and above the board, following it
    kTop,    ///< orthographic, the whole bed from above (fixed)
};

/// What to draw and how; plain data, kept apart from the renderer.
struct FrameRendererSettings {
    int width = 1280, height = 720;       ///< (px)
    ViewMode view = ViewMode::kChase;
    ChaseCameraSettings chase;
    TopCameraSettings top;
    double displacement_full_scale_m = 0.04;  ///< top of the colour scale (m)
    bool legend = true;                   ///< colour bar of the displacement scale
    bool info = true;                     ///< panel: board, time, edge angle, heading
    int text_scale = 0;                   ///< of the 7 px segment font; 0 = height / 360 (2 at 720 p).
                                          ///< The panels need about 640 x 360 px at scale 1.
    std::string label;                    ///< shown in the panel; "" = the board design's name
    Rgba background{34, 40, 52, 255};     ///< clear colour (sky)
    double slope_margin_m = 2.0;          ///< the slope plane reaches this far around the bed (m)
    double grid_m = 0.5;                  ///< grid spacing on the slope (m)
};

/// Board colours (before lighting), exposed for tests and documentation.
inline constexpr Rgba kBoardTopColour{250, 130, 20, 255};
inline constexpr Rgba kBoardNoseColour{255, 200, 50, 255};
inline constexpr Rgba kBoardStanceColour{150, 60, 10, 255};
inline constexpr Rgba kBoardBaseColour{30, 30, 36, 255};
inline constexpr Rgba kBoardEdgeColour{150, 156, 165, 255};

class FrameRenderer {
public:
    /// Creates the GL context (current in this thread), compiles the shaders.
    /// Loads libsnowdem_gl.so first if no renderer has; throws std::runtime_error
    /// naming the paths tried when it cannot be loaded.
    explicit FrameRenderer(const FrameRendererSettings& settings = {});
    ~FrameRenderer();
    FrameRenderer(FrameRenderer&&) noexcept;
    FrameRenderer& operator=(FrameRenderer&&) noexcept;

    /// Draws the frame. `view.particles` and `view.shape` may be null (not drawn).
    /// Makes the renderer's context current in the calling thread first.
    Image render(const solver::FrameView& view);
    /// render() then write_png().
    void render_png(const solver::FrameView& view, const std::filesystem::path& path);
    /// The camera render() uses for this view (for projections in tests).
    Camera camera(const solver::FrameView& view) const;
    const FrameRendererSettings& settings() const { return settings_; }
    /// Switches between the chase and the top view (same context and shaders).
    void set_view_mode(ViewMode mode) { settings_.view = mode; }
    /// GL_RENDERER of the context ("llvmpipe (...)").
    std::string gl_renderer() const;

private:
    struct Gl;  // the GL backend and what it holds: GL stays out of this header
    FrameRendererSettings settings_;
    std::unique_ptr<Gl> gl_;
};

/// Edge angle of the view's board: angle between its y axis and the slope
/// plane, + when the +y edge is down (rad).
double edge_angle_rad(const solver::FrameView& view);

}  // namespace snowdem::render
