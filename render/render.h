#pragma once
// snowdem_render: what the CLI and the service call. One include for all of it.
//
// Frames of a run (DIR/<board>/frames/NNNN.png, frame n at t = n * interval):
//
//     #include "render/render.h"
//     namespace render = snowdem::render;
//
//     render::FrameWriterSettings frames;             // 1280x720 chase view by default
//     // frames.renderer.view = render::ViewMode::kTop;   // fixed view of the whole bed
//     // frames.background_thread = true;                 // render beside the solver
//     render::FrameWriter writer(out_dir / board.name, frames);
//     solver::Observer observer;
//     observer.frame_interval_s = 0.05;              // default: ~1 % of a default run's time
//     observer.on_frame = [&](const solver::FrameView& v) { writer(v); };
//     solver::RunRecord record = solver::run_board(study, board, bed, k, observer);
//     writer.finish();                               // wait for queued frames; rethrow errors
//     for (const render::FrameRecord& f : writer.frames())   // (index, t_s, path) for the store
//         ...;
//
// The board's mesh for CAD (binary STL, mm, body frame):
//
//     render::write_board_stl(solver::BoardShape(board), out_dir / board.name / "board.stl");
//
// An animation of the frames (needs the ffmpeg CLI; never throws for its absence):
//
//     render::AnimationResult a = render::make_animation(writer.frames_dir(), out_dir / board.name / "run.mp4");
//     if (!a.written) std::fprintf(stderr, "%s\n", a.message.c_str());
//
// Study charts (needs gnuplot; throws std::runtime_error when it is missing or fails):
//
//     std::vector<std::filesystem::path> pngs =
//         render::write_study_charts(result.runs, out_dir / "charts");
//     // -> charts/trajectory.png, lateral_force.png, attack_angle.png (+ .dat/.gp beside them)
//
// One frame by hand: render::FrameRenderer r; render::write_png(r.render(view), "f.png");
// A FrameRenderer owns an OSMesa GL context current in the thread that uses it;
// make one per thread (the service's workers each get their own). The GL code
// is libsnowdem_gl.so, beside the snowdem binary (or $SNOWDEM_GL_MODULE),
// loaded by the first FrameRenderer: processes that render nothing never map
// libOSMesa / libLLVM (gl_module.h).
#include "animation.h"
#include "board_stl.h"
#include "charts.h"
#include "frame_renderer.h"
#include "frame_writer.h"
