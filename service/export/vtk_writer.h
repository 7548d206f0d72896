#pragma once
// ParaView frames of a run: particles and the board's outline (bent by a
// flexible board's beam) as VTK PolyData (.vtp, ASCII XML) plus a .pvd
// index with the frame times.
#include "solver/observer.h"

#include <string>
#include <utility>
#include <vector>

namespace snowdem::service {

class VtkWriter {
public:
    /// Writes into `directory` (created); call `write` from Observer::on_frame.
    explicit VtkWriter(std::string directory);
    ~VtkWriter();
    void write(const solver::FrameView& view);

private:
    void write_index() const;
    std::string directory_;
    std::vector<std::pair<double, std::string>> frames_;  ///< (t_s, file) per frame
};

}  // namespace snowdem::service
