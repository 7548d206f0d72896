#include "service/cli/signals.h"

#include <pthread.h>
#include <signal.h>
#include <time.h>

namespace snowdem::service {
namespace {
sigset_t stop_signals() {
    sigset_t s;
    sigemptyset(&s);
    sigaddset(&s, SIGINT);
    sigaddset(&s, SIGTERM);
    return s;
}
}  // namespace

SignalWatcher::SignalWatcher(std::function<void(int)> on_signal) : on_signal_(std::move(on_signal)) {
    const sigset_t s = stop_signals();
    pthread_sigmask(SIG_BLOCK, &s, nullptr);
    thread_ = std::thread([this] {
        const sigset_t set = stop_signals();
        const timespec tick{0, 200'000'000};
        while (!done_) {
            const int sig = sigtimedwait(&set, nullptr, &tick);
            if (sig > 0) on_signal_(sig);
        }
    });
}

SignalWatcher::~SignalWatcher() {
    done_ = true;
    thread_.join();
    const sigset_t s = stop_signals();
    pthread_sigmask(SIG_UNBLOCK, &s, nullptr);
}

}  // namespace snowdem::service
