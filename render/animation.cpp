#include "animation.h"

#include "process.h"

#include <cstdio>
#include <vector>

namespace snowdem::render {

AnimationResult make_animation(const std::filesystem::path& frames_dir, const std::filesystem::path& out_path,
                               const AnimationSettings& settings) {
    const auto ffmpeg = find_executable("ffmpeg");
    if (!ffmpeg) return {false, "ffmpeg is not installed (not on PATH): no animation written to " + out_path.string()};
    if (!std::filesystem::exists(frames_dir / "0000.png"))
        return {false, "no frames: " + (frames_dir / "0000.png").string() + " does not exist"};
    const std::string ext = out_path.extension().string();
    if (ext != ".mp4" && ext != ".gif") return {false, "animation must end in .mp4 or .gif: " + out_path.string()};

    char rate[32];
    std::snprintf(rate, sizeof rate, "%g", settings.frames_per_s);
    std::vector<std::string> argv = {ffmpeg->string(), "-y", "-loglevel", "error", "-framerate", rate,
                                     "-i", (frames_dir / "%04d.png").string()};
    if (ext == ".gif") {
        // one palette made from the whole clip, then dithered onto it
        argv.insert(argv.end(), {"-vf", "scale=" + std::to_string(settings.gif_width_px) +
                                            ":-1:flags=lanczos,split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse"});
    } else {
        argv.insert(argv.end(), {"-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                                 "-crf", "20", "-movflags", "+faststart"});
    }
    argv.push_back(out_path.string());
    const ProcessResult r = run_process(argv);
    if (r.exit_code != 0)
        return {false, "ffmpeg failed (exit " + std::to_string(r.exit_code) + ") writing " + out_path.string() + ": " +
                           r.output};
    return {true, "wrote " + out_path.string()};
}

}  // namespace snowdem::render
