#pragma once
// Writes a run's frames as PNG files while the solver runs. Use it as the
// solver's Observer::on_frame:
//
//     render::FrameWriter writer(out_dir / board_name);      // -> out_dir/<board>/frames/
//     observer.frame_interval_s = 0.05;
//     observer.on_frame = [&](const solver::FrameView& v) { writer(v); };
//     ... run ...
//     writer.finish();                                        // wait; rethrow a render error
//     for (const auto& f : writer.frames()) ...               // (index, t_s, path)
#include "frame_renderer.h"

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace snowdem::render {

struct FrameWriterSettings {
    FrameRendererSettings renderer;
    /// Also write the fixed top view of the whole bed, dir/frames_top/NNNN.png
    /// (doubles the rendering time).
    bool top_view = false;
    /// Render on a worker thread from a copy of the particles, so the solver
    /// does not wait for the frame. Off by default: a frame costs < 1 % of a
    /// default run's time (see tests/bench/render_bench.cpp).
    bool background_thread = false;
    /// With background_thread: snapshots allowed to wait; the solver blocks
    /// beyond that (each holds ~56 bytes a particle).
    std::size_t max_queued = 2;
};

/// One written frame: the nth call to operator() is frame n, file NNNN.png
/// (and frames_top/NNNN.png with the top view on).
struct FrameRecord {
    int index = 0;
    double t_s = 0;                  ///< simulated time of the frame (s)
    std::filesystem::path path;
};

class FrameWriter {
public:
    /// Frames go to dir/frames/ (created). The GL context is made lazily in
    /// the thread that renders.
    explicit FrameWriter(const std::filesystem::path& dir, const FrameWriterSettings& settings = {});
    /// Waits for queued frames; errors are swallowed here (call finish() to see them).
    ~FrameWriter();
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;

    /// Renders (or queues) the frame and writes dir/frames/NNNN.png. Without
    /// the background thread, call it from one thread at a time. Throws
    /// what rendering or writing threw (with background_thread: an earlier
    /// frame's error, at the next call).
    void operator()(const solver::FrameView& view);
    /// Waits until every queued frame is written and stops the worker; rethrows
    /// the first error. Idempotent.
    void finish();

    /// Frames written so far, in order of index.
    std::vector<FrameRecord> frames() const;
    std::filesystem::path frames_dir() const { return frames_dir_; }
    /// dir/frames_top (written only with settings.top_view).
    std::filesystem::path top_frames_dir() const { return top_frames_dir_; }
    /// Wall time spent rendering and encoding so far (s), on whichever thread.
    double render_seconds() const;

private:
    struct Snapshot;
    void render_and_write(const solver::FrameView& view, int index);
    void worker_loop();
    void rethrow_worker_error();

    std::filesystem::path frames_dir_, top_frames_dir_;
    FrameWriterSettings settings_;
    std::unique_ptr<FrameRenderer> renderer_;  ///< made in the rendering thread
    int next_index_ = 0;

    mutable std::mutex mutex_;  // guards everything below
    std::condition_variable changed_;
    std::deque<std::unique_ptr<Snapshot>> queue_;
    bool closing_ = false;
    std::exception_ptr error_;
    std::vector<FrameRecord> frames_;
    double render_seconds_ = 0;
    std::thread worker_;  // last: started after the rest is built, joined first
};

}  // namespace snowdem::render
