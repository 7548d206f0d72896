#pragma once
// An animation of a run's frames through the ffmpeg command-line tool.
#include <filesystem>
#include <string>

namespace snowdem::render {

struct AnimationSettings {
    double frames_per_s = 20.0;  ///< playback rate; 20 shows 0.05 s frames in real time
    int gif_width_px = 640;      ///< GIFs are scaled to this width (palette per file)
};

struct AnimationResult {
    bool written = false;
    std::string message;  ///< why not, or what was written
};

/// Encodes frames_dir/NNNN.png (0000, 0001, ...) into out_path: MP4 (H.264,
/// yuv420p) when it ends in .mp4, GIF when it ends in .gif. Never throws for a
/// missing ffmpeg: returns written = false with a message saying so.
AnimationResult make_animation(const std::filesystem::path& frames_dir, const std::filesystem::path& out_path,
                               const AnimationSettings& settings = {});

}  // namespace snowdem::render
