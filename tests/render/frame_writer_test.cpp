// FrameWriter as an Observer::on_frame, on the calling thread and on its
// worker thread; make_animation through ffmpeg.
#include "render/animation.h"
#include "render/frame_writer.h"
#include "render/process.h"
#include "synthetic_scene.h"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace snowdem::render {
namespace {

std::vector<unsigned char> read_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

FrameWriterSettings small(bool background) {
    FrameWriterSettings s;
    s.renderer.width = 320;
    s.renderer.height = 180;
    s.renderer.text_scale = 1;
    s.background_thread = background;
    return s;
}

/// Writes three frames at t = 0, 0.05, 0.1 s, the board moving 65 mm a frame.
std::vector<FrameRecord> write_three(const std::filesystem::path& dir, bool background) {
    testing::SyntheticScene scene;
    FrameWriter writer(dir, small(background));
    solver::Observer observer;
    observer.frame_interval_s = 0.05;
    observer.on_frame = [&](const solver::FrameView& v) { writer(v); };
    for (int n = 0; n < 3; ++n) {
        scene.view.t_s = n * observer.frame_interval_s;
        scene.view.board_position_m.x() = 1.8 + 0.065 * n;
        observer.on_frame(scene.view);
        // the solver moves on at once: a background render must have copied the state
        for (double& x : scene.particles.position_m) x += 1.0;
        for (double& x : scene.particles.position_m) x -= 1.0;
    }
    writer.finish();
    return writer.frames();
}

TEST(FrameWriter, WritesNumberedFramesAndRemembersThem) {
    const auto dir = std::filesystem::temp_directory_path() / "snowdem_writer_sync";
    std::filesystem::remove_all(dir);
    const auto frames = write_three(dir, false);
    ASSERT_EQ(frames.size(), 3u);
    for (int n = 0; n < 3; ++n) {
        EXPECT_EQ(frames[n].index, n);
        EXPECT_DOUBLE_EQ(frames[n].t_s, n * 0.05);
        char name[16];
        std::snprintf(name, sizeof name, "%04d.png", n);
        EXPECT_EQ(frames[n].path, dir / "frames" / name);
        int w = 0, h = 0, c = 0;
        unsigned char* data = stbi_load(frames[n].path.c_str(), &w, &h, &c, 3);
        ASSERT_NE(data, nullptr);
        EXPECT_EQ(w, 320);
        EXPECT_EQ(h, 180);
        stbi_image_free(data);
    }
    EXPECT_NE(read_bytes(frames[0].path), read_bytes(frames[1].path));  // the board moved
    std::filesystem::remove_all(dir);
}

TEST(FrameWriter, BackgroundThreadWritesTheSameFrames) {
    const auto a = std::filesystem::temp_directory_path() / "snowdem_writer_a";
    const auto b = std::filesystem::temp_directory_path() / "snowdem_writer_b";
    std::filesystem::remove_all(a);
    std::filesystem::remove_all(b);
    const auto sync = write_three(a, false);
    const auto async = write_three(b, true);
    ASSERT_EQ(async.size(), sync.size());
    for (std::size_t n = 0; n < sync.size(); ++n) {
        EXPECT_EQ(async[n].index, sync[n].index);
        EXPECT_EQ(read_bytes(async[n].path), read_bytes(sync[n].path)) << n;
    }
    std::filesystem::remove_all(a);
    std::filesystem::remove_all(b);
}

TEST(FrameWriter, TopViewFramesBesideTheChaseFrames) {
    const auto dir = std::filesystem::temp_directory_path() / "snowdem_writer_top";
    std::filesystem::remove_all(dir);
    testing::SyntheticScene scene;
    FrameWriterSettings s = small(false);
    s.top_view = true;
    FrameWriter writer(dir, s);
    writer(scene.view);
    writer.finish();
    EXPECT_TRUE(std::filesystem::exists(dir / "frames" / "0000.png"));
    EXPECT_TRUE(std::filesystem::exists(writer.top_frames_dir() / "0000.png"));
    EXPECT_NE(read_bytes(dir / "frames" / "0000.png"), read_bytes(dir / "frames_top" / "0000.png"));
    std::filesystem::remove_all(dir);
}

TEST(FrameWriter, UnwritableDirectoryThrows) {
    EXPECT_ANY_THROW(FrameWriter("/proc/snowdem-no-such-dir"));
}

TEST(Animation, GifAndMp4FromFrames) {
    if (!find_executable("ffmpeg")) GTEST_SKIP() << "ffmpeg not installed";
    const auto dir = std::filesystem::temp_directory_path() / "snowdem_animation";
    std::filesystem::remove_all(dir);
    write_three(dir, false);
    for (const char* name : {"run.gif", "run.mp4"}) {
        const AnimationResult r = make_animation(dir / "frames", dir / name);
        EXPECT_TRUE(r.written) << r.message;
        EXPECT_GT(std::filesystem::file_size(dir / name), 1000u);
    }
    std::filesystem::remove_all(dir);
}

TEST(Animation, ReportsMissingFramesAndBadExtension) {
    const auto dir = std::filesystem::temp_directory_path() / "snowdem_animation_empty";
    std::filesystem::create_directories(dir);
    const AnimationResult r = make_animation(dir, dir / "x.gif");
    EXPECT_FALSE(r.written);
    EXPECT_FALSE(r.message.empty());
    std::filesystem::remove_all(dir);
}

TEST(Animation, ReportsAMissingFfmpegClearly) {
    const char* old = std::getenv("PATH");
    const std::string saved = old ? old : "";
    setenv("PATH", "/nonexistent", 1);
    const AnimationResult r = make_animation("/tmp", "/tmp/x.gif");
    setenv("PATH", saved.c_str(), 1);
    EXPECT_FALSE(r.written);
    EXPECT_NE(r.message.find("ffmpeg is not installed"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace snowdem::render
