// Renders the synthetic scene once per view and checks pixels where the
// camera projection says things must be.
#include "render/colormap.h"
#include "render/frame_renderer.h"
#include "synthetic_scene.h"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

namespace snowdem::render {
namespace {

using testing::SyntheticScene;

// Colour classes that survive lighting (ambient 0.38..1 times the base colour).
bool is_board_top(const Rgba& c) { return c[0] > 150 && c[0] > c[1] + 40 && c[1] > c[2] + 30 && c[2] < 90; }
bool is_snow(const Rgba& c) {
    const int lo = std::min({c[0], c[1], c[2]}), hi = std::max({c[0], c[1], c[2]});
    return lo > 110 && hi - lo < 50 && c[2] >= c[0];
}
bool is_groove(const Rgba& c) { return c[0] > 2 * c[1] && c[0] > c[2] && c[0] > 70; }

::testing::AssertionResult near_colour(const Rgba& got, const Rgba& want, int tolerance) {
    for (int k = 0; k < 3; ++k)
        if (std::abs(int(got[k]) - int(want[k])) > tolerance)
            return ::testing::AssertionFailure() << "got (" << int(got[0]) << "," << int(got[1]) << "," << int(got[2])
                                                 << ") want (" << int(want[0]) << "," << int(want[1]) << ","
                                                 << int(want[2]) << ")";
    return ::testing::AssertionSuccess();
}

std::string describe(const Rgba& c) {
    char text[32];
    std::snprintf(text, sizeof text, "(%d,%d,%d)", c[0], c[1], c[2]);
    return text;
}

/// Pixel at the projection of p (must be on screen).
Rgba pixel_at(const Image& image, const Camera& camera, const Eigen::Vector3d& p) {
    const auto px = camera.project(p);
    EXPECT_TRUE(px.has_value());
    if (!px) return {0, 0, 0, 0};
    const int x = int(px->x()), y = int(px->y());
    EXPECT_TRUE(x >= 0 && y >= 0 && x < image.width && y < image.height) << "(" << x << "," << y << ")";
    return image.at(std::clamp(x, 0, image.width - 1), std::clamp(y, 0, image.height - 1));
}

/// The visible point of particle i: its surface point facing the camera.
Eigen::Vector3d visible_point(const SyntheticScene& scene, const Camera& camera, std::size_t i) {
    const Eigen::Vector3d c(&scene.particles.position_m[3 * i]);
    const Eigen::Vector3d toward_eye = camera.orthographic ? Eigen::Vector3d::UnitZ() : (camera.eye_m - c).normalized();
    return c + 0.8 * scene.particles.radius_m[i] * toward_eye;
}

class FrameRendererTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        scene_ = std::make_unique<SyntheticScene>();
        renderer_ = std::make_unique<FrameRenderer>();  // 1280 x 720, chase
        chase_image_ = renderer_->render(scene_->view);
        chase_camera_ = renderer_->camera(scene_->view);
        renderer_->set_view_mode(ViewMode::kTop);
        top_image_ = renderer_->render(scene_->view);
        top_camera_ = renderer_->camera(scene_->view);
    }
    static void TearDownTestSuite() {
        renderer_.reset();
        scene_.reset();
    }
    struct Shot {
        const Image& image;
        const Camera& camera;
    };
    static std::vector<Shot> shots() { return {{chase_image_, chase_camera_}, {top_image_, top_camera_}}; }

    static inline std::unique_ptr<SyntheticScene> scene_;
    static inline std::unique_ptr<FrameRenderer> renderer_;
    static inline Image chase_image_, top_image_;
    static inline Camera chase_camera_, top_camera_;
};

TEST_F(FrameRendererTest, ImageHasTheDefaultSize) {
    EXPECT_EQ(chase_image_.width, 1280);
    EXPECT_EQ(chase_image_.height, 720);
    EXPECT_EQ(chase_image_.rgba.size(), 1280u * 720u * 4u);
    EXPECT_EQ(top_image_.width, 1280);
    EXPECT_EQ(top_image_.height, 720);
}

TEST_F(FrameRendererTest, RunsOnOsMesaLlvmpipe) { EXPECT_NE(renderer_->gl_renderer().find("llvmpipe"), std::string::npos); }

TEST_F(FrameRendererTest, BackgroundInTheTopRightCorner) {
    const Rgba& bg = FrameRendererSettings{}.background;
    EXPECT_TRUE(near_colour(chase_image_.at(1279, 0), bg, 1));
    EXPECT_TRUE(near_colour(chase_image_.at(1270, 8), bg, 1));
}

TEST_F(FrameRendererTest, BoardWhereItsCentreProjects) {
    EXPECT_FALSE(chase_camera_.orthographic);
    EXPECT_TRUE(top_camera_.orthographic);
    for (const Shot& shot : shots()) {
        const Rgba c = pixel_at(shot.image, shot.camera, scene_->view.board_position_m);
        EXPECT_TRUE(is_board_top(c)) << describe(c);
    }
}

TEST_F(FrameRendererTest, UntouchedSnowWhereAParticleProjects) {
    // beside the board, outside the groove
    const std::size_t i = scene_->top_particle_near(scene_->options.board_x_m - 0.3, 0.4);
    for (const Shot& shot : shots()) {
        const Rgba c = pixel_at(shot.image, shot.camera, visible_point(*scene_, shot.camera, i));
        EXPECT_TRUE(is_snow(c)) << describe(c);
    }
}

TEST_F(FrameRendererTest, GrooveBehindTheBoardShowsTheDisplacementColour) {
    // 1.0 m behind the centre (0.25 m behind the tail): displaced by 50 mm
    const double x = scene_->options.board_x_m - 1.0;
    const std::size_t in_groove = scene_->top_particle_near(x, 0.0);
    const std::size_t beside = scene_->top_particle_near(x, 0.3);
    for (const Shot& shot : shots()) {
        const Rgba g = pixel_at(shot.image, shot.camera, visible_point(*scene_, shot.camera, in_groove));
        const Rgba s = pixel_at(shot.image, shot.camera, visible_point(*scene_, shot.camera, beside));
        EXPECT_TRUE(is_groove(g)) << "groove " << describe(g);
        EXPECT_TRUE(is_snow(s)) << "beside " << describe(s);
    }
}

TEST_F(FrameRendererTest, PngDecodesWithTheSamePixels) {
    const auto dir = std::filesystem::path(SNOWDEM_RENDER_TEST_OUT);  // kept to look at
    std::filesystem::create_directories(dir);
    const auto path = dir / "synthetic_chase.png";
    write_png(chase_image_, path);
    write_png(top_image_, dir / "synthetic_top.png");
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    ASSERT_NE(data, nullptr) << stbi_failure_reason();
    EXPECT_EQ(w, 1280);
    EXPECT_EQ(h, 720);
    long differing = 0;
    for (std::size_t i = 0; i < std::size_t(w) * h * 4; ++i) differing += data[i] != chase_image_.rgba[i];
    EXPECT_EQ(differing, 0);  // PNG is lossless; alpha is opaque on both sides
    stbi_image_free(data);
}

TEST_F(FrameRendererTest, EdgeAngleTiltsTheBoard) {
    testing::SceneOptions o;
    o.edge_angle_rad = 0.1;
    SyntheticScene tilted(o);
    EXPECT_NEAR(edge_angle_rad(tilted.view), 0.1, 1e-12);
    // +y edge down: the body +y edge point lies below the centre
    const Eigen::Vector3d left = tilted.view.board_attitude * Eigen::Vector3d(0, 0.15, 0);
    EXPECT_LT(left.z(), 0);
}

TEST(FrameRendererCloseUp, SpheresWiderThan255PixelsAreWhole) {
    // llvmpipe stops point sprites at 255 px; the quad billboards must not.
    solver::Particles p;
    const double r = 0.8;
    p.add(2.25, 0.0, r, r, 1.0, solver::kMobile);
    p.settled_position_m[2] += 1.0;  // displaced: crimson, unlike the slope behind it
    solver::FrameView view;
    view.particles = &p;
    view.board_position_m = Eigen::Vector3d(2.0, 0, 0);
    view.bed_length_m = 4, view.bed_width_m = 1.5;
    FrameRendererSettings settings;
    settings.legend = settings.info = false;
    FrameRenderer renderer(settings);
    const Image image = renderer.render(view);
    const Camera cam = renderer.camera(view);
    const auto centre = cam.project(Eigen::Vector3d(2.25, 0.0, r));
    const auto rim = cam.project(Eigen::Vector3d(2.25, 0.0, 2 * r));
    ASSERT_TRUE(centre && rim);
    const double radius_px = (*centre - *rim).norm();
    ASSERT_GT(2 * radius_px, 400);  // well past 255 px across
    for (double dx : {-0.8, -0.5, 0.0, 0.5, 0.8}) {
        const Rgba c = image.at(int(centre->x() + dx * radius_px), int(centre->y()));
        EXPECT_TRUE(is_groove(c)) << dx << " " << describe(c);
    }
}

TEST(Colormap, RunsFromSnowToCrimsonAndClamps) {
    EXPECT_EQ(displacement_colour(0.0), displacement_colour(-1.0));
    EXPECT_EQ(displacement_colour(1.0), displacement_colour(7.0));
    const Rgba snow = displacement_colour(0.0), full = displacement_colour(1.0);
    EXPECT_GT(snow[0], 230);
    EXPECT_GT(snow[2], 250);
    EXPECT_GT(full[0], 200);
    EXPECT_LT(full[1], 40);
    EXPECT_EQ(displacement_colour(0.02, 0.04), displacement_colour(0.5));
}

TEST(Camera, ChaseTargetProjectsToTheCentreColumn) {
    SyntheticScene scene;
    ChaseCameraSettings s;
    s.side_m = 0;
    const Camera cam = chase_camera(scene.view, s, 640, 360);
    const Eigen::Vector3d target(scene.options.board_x_m + s.look_ahead_m, 0, 0);
    const auto px = cam.project(target);
    ASSERT_TRUE(px);
    EXPECT_NEAR(px->x(), 320, 1e-3);  // float matrices
    EXPECT_NEAR(px->y(), 180, 1e-3);
    EXPECT_FALSE(cam.project(cam.eye_m - Eigen::Vector3d(1, 0, 0)));  // behind the eye
}

TEST(FrameRendererThreads, TwoRenderersInTwoThreadsAgree) {
    // The service renders in several workers at once: one context per thread.
    SyntheticScene scene;
    FrameRendererSettings settings;
    settings.width = 320, settings.height = 180;
    Image a, b;
    std::thread ta([&] { a = FrameRenderer(settings).render(scene.view); });
    std::thread tb([&] { b = FrameRenderer(settings).render(scene.view); });
    ta.join();
    tb.join();
    ASSERT_EQ(a.rgba.size(), 320u * 180u * 4u);
    EXPECT_TRUE(a.rgba == b.rgba);
}

}  // namespace
}  // namespace snowdem::render
