#include "frame_writer.h"

#include "solver/board_shape.h"
#include "solver/flex/flex_body.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

namespace snowdem::render {

/// What a frame needs, copied out of the solver's state (positions change
/// under a background render otherwise).
struct FrameWriter::Snapshot {
    int index = 0;
    solver::Particles particles;  // only position, settled position, radius, flag
    std::optional<solver::BoardShape> shape;
    std::optional<solver::flex::FlexBody> flex;
    solver::FrameView view;

    Snapshot(const solver::FrameView& v, int n) : index(n), view(v) {
        if (v.particles) {
            particles.position_m = v.particles->position_m;
            particles.settled_position_m = v.particles->settled_position_m;
            particles.radius_m = v.particles->radius_m;
            particles.flag = v.particles->flag;
            view.particles = &particles;
        }
        if (v.shape) {
            shape.emplace(*v.shape);
            view.shape = &*shape;
        }
        if (v.flex) {
            flex.emplace(*v.flex);
            view.flex = &*flex;
        }
    }
};

FrameWriter::FrameWriter(const std::filesystem::path& dir, const FrameWriterSettings& settings)
    : frames_dir_(dir / "frames"), top_frames_dir_(dir / "frames_top"), settings_(settings) {
    std::filesystem::create_directories(frames_dir_);
    if (settings_.top_view) std::filesystem::create_directories(top_frames_dir_);
    if (settings_.background_thread) worker_ = std::thread([this] { worker_loop(); });
}

FrameWriter::~FrameWriter() {
    try {
        finish();
    } catch (...) {
        // reported by finish() to callers who ask; a destructor must not throw
    }
}

void FrameWriter::render_and_write(const solver::FrameView& view, int index) {
    const auto start = std::chrono::steady_clock::now();
    if (!renderer_) renderer_ = std::make_unique<FrameRenderer>(settings_.renderer);
    char name[32];
    std::snprintf(name, sizeof name, "%04d.png", index);
    const std::filesystem::path path = frames_dir_ / name;
    renderer_->set_view_mode(settings_.renderer.view);
    renderer_->render_png(view, path);
    if (settings_.top_view) {
        renderer_->set_view_mode(ViewMode::kTop);
        renderer_->render_png(view, top_frames_dir_ / name);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::lock_guard lock(mutex_);
    frames_.push_back({index, view.t_s, path});
    render_seconds_ += seconds;
}

void FrameWriter::operator()(const solver::FrameView& view) {
    const int index = next_index_++;
    if (!worker_.joinable()) {  // no background thread, or finish() stopped it
        render_and_write(view, index);
        return;
    }
    rethrow_worker_error();
    auto snapshot = std::make_unique<Snapshot>(view, index);  // copy outside the lock
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return queue_.size() < std::max<std::size_t>(1, settings_.max_queued) || error_; });
    if (error_) std::rethrow_exception(error_);
    queue_.push_back(std::move(snapshot));
    changed_.notify_all();
}

void FrameWriter::worker_loop() {
    for (;;) {
        std::unique_ptr<Snapshot> job;
        bool failed = false;
        {
            std::unique_lock lock(mutex_);
            changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
            if (queue_.empty()) break;  // closing and drained
            job = std::move(queue_.front());
            queue_.pop_front();
            failed = error_ != nullptr;
            changed_.notify_all();  // room in the queue
        }
        if (failed) continue;  // drop frames after an error; finish() reports it
        try {
            render_and_write(job->view, job->index);
        } catch (...) {
            std::lock_guard lock(mutex_);
            if (!error_) error_ = std::current_exception();
            changed_.notify_all();
        }
    }
    // The context belongs to this thread: free it here.
    renderer_.reset();
}

void FrameWriter::rethrow_worker_error() {
    std::lock_guard lock(mutex_);
    if (error_) std::rethrow_exception(error_);
}

void FrameWriter::finish() {
    if (worker_.joinable()) {
        {
            std::lock_guard lock(mutex_);
            closing_ = true;
        }
        changed_.notify_all();
        worker_.join();
    }
    rethrow_worker_error();
}

std::vector<FrameRecord> FrameWriter::frames() const {
    std::lock_guard lock(mutex_);
    std::vector<FrameRecord> out = frames_;
    std::sort(out.begin(), out.end(), [](const FrameRecord& a, const FrameRecord& b) { return a.index < b.index; });
    return out;
}

double FrameWriter::render_seconds() const {
    std::lock_guard lock(mutex_);
    return render_seconds_;
}

}  // namespace snowdem::render
