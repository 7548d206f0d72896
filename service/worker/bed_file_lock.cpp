#include "service/worker/bed_file_lock.h"

#include "solver/errors.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <ctime>
#include <thread>

namespace snowdem::service {

double seconds_since_modified(int fd) {
    struct stat st {};
    if (::fstat(fd, &st) != 0) return 0;
    timespec now{};
    ::clock_gettime(CLOCK_REALTIME, &now);
    return double(now.tv_sec - st.st_mtim.tv_sec) + 1e-9 * double(now.tv_nsec - st.st_mtim.tv_nsec);
}

BedFileLock::BedFileLock(const std::string& path, double stale_s, const std::function<bool()>& keep_waiting) {
    fd_ = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
    if (fd_ < 0) return;  // no lock possible: building twice is only wasteful
    while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        if (!keep_waiting()) {
            ::close(fd_);
            fd_ = -1;
            throw solver::Cancelled();
        }
        // the holder touches the file as it builds: silence means stopped or hung
        if (seconds_since_modified(fd_) > stale_s) return;
        std::this_thread::sleep_for(std::chrono::duration<double>(kPoll_s));
    }
    held_ = true;
    touch();
}

BedFileLock::~BedFileLock() {
    if (fd_ >= 0) ::close(fd_);
}

void BedFileLock::touch() {
    if (!held_) return;
    const auto now = std::chrono::steady_clock::now();
    if (touched_ != std::chrono::steady_clock::time_point{} && now - touched_ < std::chrono::seconds(1)) return;
    ::futimens(fd_, nullptr);
    touched_ = now;
}

}  // namespace snowdem::service
