// snowdem run STUDY.json --out DIR: one study, no server. Every board's
// results are written as soon as the board finishes, so an interrupted study
// keeps what it has done.
#include "service/cli/commands.h"
#include "service/cli/option_help.h"
#include "service/cli/progress_printer.h"
#include "service/cli/shared_options.h"
#include "service/export/study_files.h"
#include "service/export/vtk_writer.h"

#include "render/render.h"

#include "schema/results_codec.h"
#include "schema/scenario_codec.h"
#include "solver/errors.h"
#include "solver/study.h"
#include "solver/study_comparison.h"

#include <CLI/CLI.hpp>
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

namespace snowdem::service {

namespace {

// The line printed when a run ends.
void print_run_line(const solver::RunRecord& r) {
    const auto& s = r.summary;
    std::fprintf(stderr, "%s bed %d: final Y %+.3f m, attack %+.2f deg, %.0f s wall\n", r.board_name.c_str(),
                 r.bed_index + 1, s.final_lateral_m, s.mean_attack_angle_rad * 180 / 3.141592653589793, s.wall_s);
}

// What a run writes besides its results: PNG frames (with the board's STL and
// an MP4) and ParaView frames, on one frame clock.
struct RunExtras {
    bool frames = false;
    bool top_view = false;
    double frame_interval_s = 0.05;
    double vtk_every_s = 0;
};

// The options of `snowdem run`; the defaults are those its --help states.
struct RunOptions {
    std::string study_path, out_dir, bed_cache;
    int threads = omp_get_max_threads();
    int jobs = 1;
    RunExtras extras;
};

// One (board, bed) run, its frames written into board_dir as it goes. Each
// call renders with its own FrameRenderer (its own GL context): calls may run
// in several threads at once.
solver::RunRecord run_with_extras(const solver::Study& study, const solver::BoardDesign& board,
                                  const solver::SnowBed& bed, int bed_index, solver::Observer observer,
                                  const RunExtras& x, const std::string& board_dir) {
    std::unique_ptr<VtkWriter> vtk;
    std::unique_ptr<render::FrameWriter> png;
    if (x.vtk_every_s > 0) vtk = std::make_unique<VtkWriter>(board_dir + "/vtk");
    if (x.frames) {
        render::FrameWriterSettings settings;
        settings.top_view = x.top_view;
        png = std::make_unique<render::FrameWriter>(board_dir, settings);
        render::write_board_stl(solver::BoardShape(board), board_dir + "/board.stl");
    }
    // one frame clock: PNG frames every frame_interval_s, VTK frames at the
    // first frame time past each multiple of vtk_every_s
    observer.frame_interval_s = x.frames ? x.frame_interval_s : x.vtk_every_s;
    long vtk_written = 0;
    std::optional<solver::flex::FlexBody> last_bend;  // a flexible board's beam at the last frame
    observer.on_frame = [&](const solver::FrameView& v) {
        if (png) (*png)(v);
        if (png && v.flex) last_bend = *v.flex;
        if (vtk && v.t_s + 1e-9 >= vtk_written * x.vtk_every_s) {
            vtk->write(v);
            ++vtk_written;
        }
    };
    if (!png && !vtk) observer.on_frame = nullptr, observer.frame_interval_s = 0;
    solver::RunRecord r = solver::run_board(study, board, bed, bed_index, observer);
    if (png) {
        png->finish();
        if (last_bend)
            render::write_bent_board_stl(solver::BoardShape(board), *last_bend, board_dir + "/board_bent.stl");
        const auto anim = render::make_animation(png->frames_dir(), board_dir + "/run.mp4");
        if (!anim.written) std::fprintf(stderr, "snowdem run: no animation: %s\n", anim.message.c_str());
    }
    return r;
}

// Runs the study's (board, bed) pairs `jobs` at a time, each starting on
// threads_each OpenMP threads (the `spare` ones that do not divide evenly
// are shared among the runs from the start): on few cores, two runs of one
// thread each waste less than one run's threads waiting for each other.
// When nothing is left to start, a
// worker that ends gives its threads to the runs still going (a run's bits do
// not depend on its threads: kRunForceBlocks), so the study's last run does
// not finish on one core while the other idles. Results go to `outputs` in
// study order, each as soon as those before it are in. The first failure
// stops the other runs and is rethrown.
void run_concurrently(const solver::Study& study, const std::vector<solver::SnowBed>& beds, int first_bed, int jobs,
                      int threads_each, int spare, const RunExtras& extras, ProgressPrinter& printer,
                      StudyFiles& outputs) {
    struct Task {
        const solver::BoardDesign* board;
        int bed;
    };
    std::vector<Task> tasks;
    for (const auto& board : study.boards)
        for (int k = first_bed; k < static_cast<int>(beds.size()); ++k) tasks.push_back({&board, k});
    std::mutex mutex;  // guards everything below, the printer and the outputs
    std::vector<std::optional<solver::RunRecord>> finished(tasks.size());
    std::vector<std::optional<solver::Progress>> running(tasks.size());
    std::size_t next = 0, added = 0;
    int spare_threads = spare;  // and those of the workers that found nothing left to start
    std::exception_ptr failure;
    const auto start = std::chrono::steady_clock::now();
    // run i's threads: its own and its share of the spare ones, split evenly
    // over the running runs in study order (caller holds the mutex)
    const auto threads_of = [&](std::size_t i) {
        int count = 0, rank = 0;
        for (std::size_t k = 0; k < tasks.size(); ++k)
            if (running[k]) {
                rank += k < i;
                ++count;
            }
        if (count == 0) return threads_each;  // (not running: not asked)
        return threads_each + spare_threads / count + (rank < spare_threads % count ? 1 : 0);
    };
    // one progress line for all running runs (caller holds the mutex); the
    // ETA is the whole study's, queued runs included, from the pace so far
    const auto report = [&] {
        solver::Progress all;
        all.phase = "runs " + std::to_string(added) + "/" + std::to_string(tasks.size()) + " done:";
        double fraction = static_cast<double>(added);
        for (std::size_t i = 0; i < tasks.size(); ++i) {
            if (!running[i]) continue;
            char part[96];
            std::snprintf(part, sizeof part, " %s %.0f%%", tasks[i].board->name.c_str(), 100 * running[i]->fraction);
            all.phase += part;
            if (const int t = threads_of(i); t > threads_each) all.phase += " on " + std::to_string(t) + " threads";
            fraction += running[i]->fraction;  // a running run is not among the `added`
            all.particle_steps_per_s += running[i]->particle_steps_per_s;
        }
        all.fraction = fraction / tasks.size();
        const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        all.eta_s = all.fraction > 0 ? elapsed_s * (1 - all.fraction) / all.fraction : 0;
        printer(all);
    };
    const auto work = [&] {
        omp_set_num_threads(threads_each);  // this thread's parallel regions
        for (;;) {
            std::size_t i;
            std::string board_dir;
            {
                const std::lock_guard<std::mutex> hold(mutex);
                if (failure || next == tasks.size()) {
                    spare_threads += threads_each;
                    return;
                }
                i = next++;
                running[i] = solver::Progress{};
                board_dir = outputs.run_directory(tasks[i].board->name, tasks[i].bed);
            }
            try {
                solver::Observer observer;
                observer.on_progress = [&, i](const solver::Progress& p) {
                    const std::lock_guard<std::mutex> hold(mutex);
                    running[i] = p;
                    report();
                    return !failure;
                };
                observer.threads = [&, i] {
                    const std::lock_guard<std::mutex> hold(mutex);
                    return threads_of(i);
                };
                const Task& task = tasks[i];
                solver::RunRecord r =
                    run_with_extras(study, *task.board, beds[task.bed], task.bed, observer, extras, board_dir);
                const std::lock_guard<std::mutex> hold(mutex);
                running[i].reset();
                finished[i] = std::move(r);
                for (; added < tasks.size() && finished[added]; ++added) {
                    printer.finish();
                    print_run_line(*finished[added]);
                    outputs.add(std::move(*finished[added]));
                }
            } catch (...) {
                const std::lock_guard<std::mutex> hold(mutex);
                running[i].reset();
                if (!failure) failure = std::current_exception();
                return;
            }
        }
    };
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j) pool.emplace_back(work);
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
}

int run_study(const RunOptions& o) {
    const std::string& study_path = o.study_path;
    const std::string& out_dir = o.out_dir;
    const auto decoded = read_study_file(study_path);
    if (!decoded.ok()) {
        std::fprintf(stderr, "snowdem run: %s is not a valid study:\n", study_path.c_str());
        print_study_errors(decoded.errors);
        return 2;
    }
    const solver::Study& study = *decoded.value;
    const long threads = o.threads;
    const long jobs = std::min<long>(o.jobs, static_cast<long>(study.boards.size()) * study.bed_count);
    omp_set_num_threads(static_cast<int>(threads));
    const solver::BedCache cache(o.bed_cache);
    std::filesystem::create_directories(out_dir);

    ProgressPrinter printer;
    solver::Observer observer;
    observer.on_progress = [&](const solver::Progress& p) { return printer(p); };
    const auto start = std::chrono::steady_clock::now();
    std::fprintf(stderr, "snowdem run: study '%s', %zu boards x %d beds, %d threads%s, bed cache %s\n",
                 study.name.c_str(), study.boards.size(), study.bed_count, static_cast<int>(threads),
                 jobs > 1 ? (", " + std::to_string(jobs) + " runs at a time").c_str() : "", cache.directory().c_str());

    StudyFiles outputs(out_dir, study);
    try {
        const int threads_each = std::max(1, static_cast<int>(threads / jobs));
        const RunExtras& extras = o.extras;
        // look by look: bed_count beds, then (comparing until resolved) more
        // beds until every decision is made or the plan's last look
        std::vector<solver::SnowBed> beds;
        for (int look = study.bed_count; look > 0;
             look = solver::next_bed_count(study, static_cast<int>(beds.size()),
                                           solver::compare_boards(study, outputs.runs()))) {
            const int first_bed = static_cast<int>(beds.size());
            if (first_bed > 0)
                std::fprintf(stderr, "unresolved after %d beds: adding beds %d to %d\n", first_bed, first_bed + 1, look);
            for (int k = first_bed; k < look; ++k) {
                const auto bed_start = std::chrono::steady_clock::now();
                beds.push_back(cache.get(study.snow, study.bed, study.bed.seed + k, observer));
                printer.finish();
                // built, or loaded from the cache: how long the runs waited for it
                const double bed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - bed_start).count();
                std::fprintf(stderr, "bed %d: %zu mobile + %zu fixed particles, surface %.1f mm, key %s, ready in %.0f s\n",
                             k + 1, beds.back().particles.count(solver::kMobile),
                             beds.back().particles.count(solver::kFixed), 1e3 * beds.back().surface_height_m,
                             beds.back().key.c_str(), bed_s);
            }
            if (jobs > 1)
                run_concurrently(study, beds, first_bed, static_cast<int>(jobs), threads_each,
                                 std::max(0, static_cast<int>(threads) - static_cast<int>(jobs) * threads_each), extras,
                                 printer, outputs);
            else
                for (const auto& board : study.boards)
                    for (int k = first_bed; k < look; ++k) {
                        const std::string board_dir = outputs.run_directory(board.name, k);
                        outputs.add(run_with_extras(study, board, beds[k], k, observer, extras, board_dir));
                        printer.finish();
                        print_run_line(outputs.runs().back());
                    }
        }
    } catch (const solver::NumericalFailure& e) {
        printer.finish();
        outputs.fail(e.what());
        std::fprintf(stderr, "snowdem run: %s\n", e.what());
        return 3;
    } catch (const solver::InvalidScenario& e) {
        printer.finish();
        std::fprintf(stderr, "snowdem run: %s\n", e.what());
        return 2;
    }
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (o.extras.frames) {
        try {
            render::write_study_charts(outputs.runs(), out_dir + "/charts");
            render::write_metrics_chart(solver::study_table(study, outputs.runs()), out_dir + "/charts");
            if (!study.sweep.field.empty())
                render::write_sweep_chart(solver::sweep_responses(study, outputs.runs()), study.sweep, out_dir + "/charts");
        } catch (const std::exception& e) {
            std::fprintf(stderr, "snowdem run: no charts: %s\n", e.what());
        }
    }
    outputs.finish(wall_s);
    std::printf("%s\n", schema::format_table(solver::study_table(study, outputs.runs())).c_str());
    std::printf("%s", schema::format_comparisons(solver::compare_boards(study, outputs.runs())).c_str());
    if (const std::string fit = schema::format_sweep(study, solver::sweep_responses(study, outputs.runs())); !fit.empty())
        std::printf("\n%s", fit.c_str());
    std::printf("intervals: %.4g %% over %zu beds%s; members: the beds that would resolve an unresolved comparison\n",
                100 * solver::comparison_level(study), outputs.runs().size() / std::max<std::size_t>(1, study.boards.size()),
                solver::until_resolved(study) ? " (each look's level, 95 % over all looks)" : "");
    std::printf("study wall time %.0f s; results in %s\n", wall_s, out_dir.c_str());
    return 0;
}

}  // namespace

Command add_run_command(CLI::App& app) {
    auto o = std::make_shared<RunOptions>();
    CLI::App* sub = app.add_subcommand("run", "run a study (several boards on the same snow beds), no server");
    sub->add_option("STUDY", o->study_path, "the study (JSON, schema/scenario.schema.json)")
        ->required()
        ->check(existing_file());
    sub->add_option("--out", o->out_dir, "output folder: summary.json, one folder a board")
        ->required()
        ->type_name("DIR");
    sub->add_option("--threads", o->threads, "OpenMP threads in all")
        ->type_name("N")
        ->check(within(1, 256))
        ->default_str("all cores (" + std::to_string(o->threads) + ")");
    sub->add_option("--jobs", o->jobs, "(board, bed) runs at a time, sharing the threads")->type_name("N")->check(within(1, 64));
    add_bed_cache_option(*sub, o->bed_cache);
    sub->add_flag("--frames", o->extras.frames, "write PNG frames, board.stl and run.mp4 per run, and the study's charts");
    sub->add_option("--frame-interval", o->extras.frame_interval_s, "simulated time between PNG frames (s)")
        ->type_name("S")
        ->check(within(1e-4, 1e3));
    sub->add_flag("--top-view", o->extras.top_view, "frames from above instead of the side");
    sub->add_option("--vtk-every", o->extras.vtk_every_s, "simulated time between ParaView (VTK) frames (s); 0: none")
        ->type_name("S")
        ->check(within(0, 1e3));
    return {sub, [o] { return run_study(*o); }};
}

}  // namespace snowdem::service
