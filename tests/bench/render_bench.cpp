// render_bench: seconds per frame at 1280x720 for 66 k and 400 k particles
// with 1 and 2 llvmpipe threads, and what that costs a run at the default frame
// interval. Not a test. llvmpipe reads LP_NUM_THREADS once, when the first
// context is made, so the bench runs itself once per thread count:
//
//     render_bench                  # table for LP_NUM_THREADS = 1 and 2
//     render_bench --threads 2      # one row set, in this process
//     render_bench --frames 5 --solver-rate 3.6e6
#include "render/frame_renderer.h"
#include "render/frame_writer.h"
#include "service/cli/option_help.h"
#include "synthetic_scene.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

using namespace snowdem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Case {
    long particles;
    double radius_m;  // 20 mm spheres for the default bed; 10 mm for a fine 400 k bed
};

/// One process, one thread count: prints "threads particles render_s png_s snapshot_s".
int run_cases(int threads, int frames) {
    const auto out = std::filesystem::temp_directory_path() / "snowdem_render_bench";
    std::filesystem::create_directories(out);
    for (const Case c : {Case{66'000, 0.010}, Case{400'000, 0.005}}) {
        render::testing::SceneOptions o;
        o.bed_length_m = 4.0, o.bed_width_m = 1.5, o.radius_m = c.radius_m, o.particles = c.particles;
        o.board_x_m = 2.0, o.edge_angle_rad = 0.12;
        render::testing::SyntheticScene scene(o);
        render::FrameRenderer renderer;  // 1280 x 720 chase view
        render::write_png(renderer.render(scene.view), out / ("bench_" + std::to_string(c.particles) + ".png"));  // warm-up
        double render_s = 0, png_s = 0;
        const std::clock_t cpu0 = std::clock();  // all threads: robust to a loaded machine
        for (int k = 0; k < frames; ++k) {
            scene.view.board_position_m.x() += 0.01;
            const auto t0 = Clock::now();
            const render::Image image = renderer.render(scene.view);
            render_s += seconds_since(t0);
            const auto t1 = Clock::now();
            render::write_png(image, out / "bench_frame.png");
            png_s += seconds_since(t1);
        }
        const double cpu_s = double(std::clock() - cpu0) / CLOCKS_PER_SEC / frames;
        // What a background-thread FrameWriter costs the solver thread: the copy.
        const auto t2 = Clock::now();
        for (int k = 0; k < frames; ++k) {
            solver::Particles copy;
            copy.position_m = scene.particles.position_m;
            copy.settled_position_m = scene.particles.settled_position_m;
            copy.radius_m = scene.particles.radius_m;
            copy.flag = scene.particles.flag;
        }
        const double snapshot_s = seconds_since(t2) / frames;
        std::printf("ROW %d %ld %.4f %.4f %.5f %.4f\n", threads, long(scene.particles.size()), render_s / frames,
                    png_s / frames, snapshot_s, cpu_s);
        std::fflush(stdout);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    int threads = 0, frames = 5;
    double solver_rate = 3.6e6;  // assumed solver rate (particle-steps/s), to set a frame's cost against the stepping between frames; --solver-rate gives today's
    double dt_s = 2e-5, interval_s = 0.05;
    CLI::App app("seconds per frame at 1280x720 for 66 k and 400 k particles, and their share of a run",
                 "render_bench");
    snowdem::service::use_house_help(app);
    app.add_option("--threads", threads, "llvmpipe threads: one row set in this process; 0 runs itself for 1 and 2")
        ->type_name("N")->check(snowdem::service::within(0, 256));
    app.add_option("--frames", frames, "frames timed a case")->type_name("K")->check(snowdem::service::within(1, 1e6));
    app.add_option("--solver-rate", solver_rate, "the solver's rate a frame's cost is set against (particle-steps/s)")
        ->type_name("PS_PER_S");
    app.add_option("--dt", dt_s, "the time step between frames (s)")->type_name("S");
    if (const auto code = snowdem::service::parse_command_line(app, argc, argv)) return *code;
    if (threads > 0) {
        setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);  // before the first context
        return run_cases(threads, frames);
    }

    std::printf("render_bench: 1280x720 chase view, synthetic bed 4.0 x 1.5 m, %d frames a case\n", frames);
    std::printf("%-8s %-10s %-11s %-11s %-11s %-11s %-13s %-s\n", "threads", "particles", "render_s", "png_s", "frame_s",
                "frame_cpu_s", "snapshot_s", "run_share");
    for (int t : {1, 2}) {
        const std::string command = std::string(argv[0]) + " --threads " + std::to_string(t) + " --frames " + std::to_string(frames);
        std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
        if (!pipe) return 1;
        char line[256];
        while (std::fgets(line, sizeof line, pipe.get())) {
            int th = 0;
            long n = 0;
            double render_s = 0, png_s = 0, snapshot_s = 0, cpu_s = 0;
            if (std::sscanf(line, "ROW %d %ld %lf %lf %lf %lf", &th, &n, &render_s, &png_s, &snapshot_s, &cpu_s) != 6)
                continue;
            // A frame every interval_s of simulated time = interval_s / dt steps of n particles.
            const double solver_s = interval_s / dt_s * double(n) / solver_rate;
            const double frame_s = render_s + png_s;
            std::printf("%-8d %-10ld %-11.4f %-11.4f %-11.4f %-11.4f %-13.5f %.2f %%\n", th, n, render_s, png_s, frame_s,
                        cpu_s, snapshot_s, 100 * frame_s / (solver_s + frame_s));
        }
    }
    std::printf("frame_s: wall seconds a frame (render + PNG); frame_cpu_s: CPU seconds a frame, all threads\n");
    std::printf("run_share: frame_s / (solver time per %.3g s frame interval + frame_s), solver at %.3g particle-steps/s,"
                " dt %.3g s\n", interval_s, solver_rate, dt_s);
    return 0;
}
