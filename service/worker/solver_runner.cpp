#include "service/worker/solver_runner.h"

#include "service/worker/bed_supply.h"

#include "render/render.h"
#include "schema/scenario_codec.h"
#include "solver/board_run.h"
#include "solver/errors.h"
#include "solver/snow_bed.h"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

namespace snowdem::service {
namespace {

// Progress of a job: the bed phase takes the first fifth, the run the rest.
constexpr double kBedShare = 0.2;

std::string read_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// A scratch directory for one job's renders, removed when the job ends.
class ScratchDir {
public:
    explicit ScratchDir(const std::string& tag)
        : path_(std::filesystem::temp_directory_path() /
                ("snowdem-job-" + tag + "-" + std::to_string(::getpid()) + "-" +
                 std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id())))) {
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

// Raises this thread's OpenMP threads to at least `want` (at most the
// machine's cores) for its lifetime, then puts the count back.
class BedThreads {
public:
    explicit BedThreads(int want) : before_(omp_get_max_threads()) {
        const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        omp_set_num_threads(std::max(before_, std::min(want, cores)));
    }
    ~BedThreads() { omp_set_num_threads(before_); }
    BedThreads(const BedThreads&) = delete;
    BedThreads& operator=(const BedThreads&) = delete;

private:
    int before_;
};

}  // namespace

JobRunner make_solver_runner(const std::string& bed_cache_dir, int threads, double frame_interval_s) {
    return make_solver_runner(BedSupplyOptions{bed_cache_dir}, threads, frame_interval_s);
}

JobRunner make_solver_runner(const BedSupplyOptions& beds, int threads, double frame_interval_s) {
    std::filesystem::create_directories(beds.cache_dir);
    return [beds, threads, frame_interval_s](const ClaimedJob& job, const JobControl& control) {
        if (threads > 0) omp_set_num_threads(threads);  // this worker thread's parallel regions
        const auto decoded = schema::decode_study(nlohmann::json::parse(job.scenario_json));
        if (!decoded.ok())
            throw solver::InvalidScenario("stored scenario does not decode: " +
                                          (decoded.errors.empty() ? std::string("?") : decoded.errors[0].pointer + " " +
                                                                                           decoded.errors[0].message));
        const solver::Study& study = *decoded.value;
        if (study.boards.size() != 1) throw solver::InvalidScenario("a run holds exactly one board");
        const std::uint64_t seed = study.bed.seed + static_cast<std::uint64_t>(job.bed_index);
        const std::string key = solver::bed_key(study.snow, study.bed, seed);

        solver::Observer bed_observer;
        bed_observer.on_progress = [&](const solver::Progress& p) {
            return control.progress(kBedShare * p.fraction, p.phase);
        };
        const std::string waiting = "waiting for bed " + key.substr(0, 12);
        // A bed is the same on any thread count (solver::kBedForceBlocks), so it
        // is settled on that many threads even by a one-thread worker: a study's
        // other runs wait for this bed meanwhile, their cores idle.
        solver::SnowBed bed = [&] {
            const BedThreads bed_threads(solver::kBedForceBlocks);
            return supply_bed(beds, study.snow, study.bed, seed, [&] { return control.progress(0.0, waiting); },
                              bed_observer);
        }();
        solver::Observer run_observer;
        run_observer.on_progress = [&](const solver::Progress& p) {
            return control.progress(kBedShare + (1.0 - kBedShare) * p.fraction, p.phase);
        };
        // Frames: PNGs every frame_interval_s rendered off-screen in this worker
        // thread, kept as BLOBs with the results (one transaction: a retried run
        // leaves no orphan files), plus the board's STL (a flexible board's also as
        // bent at the last frame, board_bent.stl) and an animation.
        RunResults results;
        std::unique_ptr<ScratchDir> scratch;
        std::unique_ptr<render::FrameWriter> frames;
        std::optional<solver::flex::FlexBody> last_bend;  // a flexible board's beam at the last frame
        if (frame_interval_s > 0) {
            scratch = std::make_unique<ScratchDir>(std::to_string(job.run_id));
            frames = std::make_unique<render::FrameWriter>(scratch->path());
            run_observer.frame_interval_s = frame_interval_s;
            run_observer.on_frame = [&](const solver::FrameView& v) {
                (*frames)(v);
                if (v.flex) last_bend = *v.flex;
            };
        }
        results.record = solver::run_board(study, study.boards[0], bed, job.bed_index, run_observer);
        if (frames) {
            frames->finish();
            for (const render::FrameRecord& f : frames->frames())
                results.frames.push_back({f.index, f.t_s, read_bytes(f.path)});
            const auto stl = scratch->path() / "board.stl";
            render::write_board_stl(solver::BoardShape(study.boards[0]), stl);
            results.files.push_back({"board.stl", "model/stl", read_bytes(stl)});
            if (last_bend) {
                const auto bent = scratch->path() / "board_bent.stl";
                render::write_bent_board_stl(solver::BoardShape(study.boards[0]), *last_bend, bent);
                results.files.push_back({"board_bent.stl", "model/stl", read_bytes(bent)});
            }
            const auto mp4 = scratch->path() / "animation.mp4";
            if (render::make_animation(frames->frames_dir(), mp4).written)
                results.files.push_back({"animation.mp4", "video/mp4", read_bytes(mp4)});
        }
        return results;
    };
}

}  // namespace snowdem::service
