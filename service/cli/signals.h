#pragma once
// SIGINT/SIGTERM as an event: the watcher blocks both signals in the thread
// that constructs it (construct it before any other thread starts, so every
// thread inherits the mask) and calls `on_signal` on its own thread.
#include <atomic>
#include <functional>
#include <thread>

namespace snowdem::service {

class SignalWatcher {
public:
    explicit SignalWatcher(std::function<void(int signal)> on_signal);
    ~SignalWatcher();  ///< stops watching, joins, restores the mask
    SignalWatcher(const SignalWatcher&) = delete;
    SignalWatcher& operator=(const SignalWatcher&) = delete;

private:
    std::function<void(int)> on_signal_;
    std::atomic<bool> done_{false};
    std::thread thread_;
};

}  // namespace snowdem::service
