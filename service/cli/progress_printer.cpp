#include "service/cli/progress_printer.h"

#include <cstdio>
#include <unistd.h>

namespace snowdem::service {

ProgressPrinter::ProgressPrinter(double min_interval_s)
    : min_interval_s_(min_interval_s), tty_(::isatty(STDERR_FILENO)), last_() {}

bool ProgressPrinter::operator()(const solver::Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    const bool new_phase = p.phase.substr(0, 12) != last_phase_.substr(0, 12);
    const double since = std::chrono::duration<double>(now - last_).count();
    if (!new_phase && since < (tty_ ? 0.5 : min_interval_s_)) return true;
    last_ = now;
    if (new_phase && tty_ && !last_phase_.empty()) std::fputc('\n', stderr);
    last_phase_ = p.phase;
    std::fprintf(stderr, "%s%-48s %5.1f%%  ETA %5.0f s  %6.2f M particle-steps/s%s", tty_ ? "\r" : "",
                 p.phase.c_str(), 100 * p.fraction, p.eta_s, p.particle_steps_per_s / 1e6, tty_ ? "" : "\n");
    std::fflush(stderr);
    return true;
}

void ProgressPrinter::finish() {
    if (tty_ && !last_phase_.empty()) std::fputc('\n', stderr);
    last_phase_.clear();
}

}  // namespace snowdem::service
