#pragma once
// Progress of long work on stderr: phase, percent, ETA, particle-steps/s;
// one line rewritten in place on a terminal, a line every few seconds otherwise.
#include "solver/observer.h"

#include <chrono>
#include <string>

namespace snowdem::service {

class ProgressPrinter {
public:
    explicit ProgressPrinter(double min_interval_s = 2.0);
    /// Usable as Observer::on_progress; always returns true (never cancels).
    bool operator()(const solver::Progress& p);
    /// Ends the current line.
    void finish();

private:
    double min_interval_s_;
    bool tty_;
    std::chrono::steady_clock::time_point last_;
    std::string last_phase_;
};

}  // namespace snowdem::service
