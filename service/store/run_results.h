#pragma once
// What a finished run leaves in the store, as plain data: its record (samples,
// averages, summary), its rendered frames and its other files.
#include "solver/run_record.h"

#include <cstdint>
#include <string>
#include <vector>

namespace snowdem::service {

/// One rendered frame: frame n is at t = n * frame_interval_s.
struct Frame {
    int n = 0;
    double t_s = 0;   ///< (s)
    std::string png;  ///< PNG bytes
};

/// A named artefact of a run other than frames (board.stl, animation.gif).
struct RunFile {
    std::string name, content_type, data;
};

struct RunResults {
    solver::RunRecord record;
    std::vector<Frame> frames;
    std::vector<RunFile> files;
};

/// A stored frame without its bytes.
struct FrameInfo {
    int n = 0;
    double t_s = 0;
    std::int64_t bytes = 0;
};

}  // namespace snowdem::service
