// The last frame of a study's first board on a cached bed, drawn by the
// frame renderer with its chase camera moved to the board's side: the bend
// shows where the view from behind hides it (docs/images/flex_side_frame.png).
// Not built with the project; from the repository root, after a build:
//   c++ -O2 -std=c++20 -fopenmp -I. -isystem /usr/include/eigen3 docs/notes/flex/side_frame.cpp \
//       build/render/libsnowdem_render.a build/schema/libsnowdem_schema.a build/solver/libsnowdem_solver.a \
//       build/solver/stats/libsnowdem_stats.a -ldl -lz -lstb -lpthread -o /tmp/side_frame
//   OMP_NUM_THREADS=1 SNOWDEM_GL_MODULE=build/service/libsnowdem_gl.so /tmp/side_frame \
//       docs/notes/flex/flex_frame.json BED.bin side.png 0.25 -2.4 0.45 24
// with BED.bin the bed `snowdem run docs/notes/flex/flex_frame.json --bed-cache DIR` left in DIR;
// the numbers: the camera's distance behind the centre, its side (m, < 0 right of the heading),
// its height (m) and its vertical field of view (deg). The committed image is
// its top 400 rows in 128 colours: ffmpeg -i side.png -vf "crop=960:400:0:0,
// split[a][b];[a]palettegen=max_colors=128[p];[b][p]paletteuse=dither=none".
#include "render/frame_renderer.h"
#include "schema/scenario_codec.h"
#include "solver/board_run.h"
#include "solver/snow_bed.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace snowdem;

int main(int argc, char** argv) {
    if (argc != 8) return 2;
    std::ifstream in(argv[1]);
    std::stringstream text;
    text << in.rdbuf();
    const auto decoded = schema::decode_study_text(text.str());
    if (!decoded.ok()) return 2;
    const solver::Study& study = *decoded.value;
    const solver::SnowBed bed = solver::load_bed(argv[2]);
    render::FrameRendererSettings settings;
    settings.chase.distance_m = std::stod(argv[4]);
    settings.chase.side_m = std::stod(argv[5]);
    settings.chase.height_m = std::stod(argv[6]);
    settings.chase.look_ahead_m = 0;
    settings.chase.fov_y_deg = std::stod(argv[7]);
    settings.width = 960, settings.height = 540;
    render::FrameRenderer renderer(settings);
    solver::Observer watch;
    watch.frame_interval_s = study.run.duration_s;
    int n = 0;
    watch.on_frame = [&](const solver::FrameView& v) {
        if (n++ == 1) renderer.render_png(v, argv[3]);  // frame 1: t = duration_s
    };
    solver::run_board(study, study.boards[0], bed, 0, watch);
    std::printf("frames %d\n", n);
}
