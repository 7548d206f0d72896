// The bed lock of a host: a builder that stops holding it (SIGSTOP, hung)
// delays another worker's bed by the stale time at most, and a builder that
// is busy keeps the others waiting for its file.
#include "service/worker/bed_file_lock.h"
#include "service/worker/bed_supply.h"

#include "../test_support.h"
#include "schema/scenario_codec.h"
#include "solver/errors.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

namespace snowdem::test {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// A child process that takes the flock of `path`, then stops itself (as a
/// SIGSTOPped worker would) or, with `touch_s` > 0, touches the file every
/// 0.1 s for `touch_s` and exits (a builder at work). Killed on destruction.
class LockHolder {
public:
    LockHolder(const std::string& path, double touch_s) {
        int ready[2];
        if (::pipe(ready) != 0) return;
        pid_ = ::fork();
        if (pid_ == 0) {
            const int fd = ::open(path.c_str(), O_CREAT | O_RDWR, 0644);
            if (fd < 0 || ::flock(fd, LOCK_EX) != 0) ::_exit(1);
            ::futimens(fd, nullptr);
            (void)!::write(ready[1], "x", 1);
            if (touch_s <= 0) {
                ::raise(SIGSTOP);
                ::_exit(0);
            }
            for (int i = 0; i < static_cast<int>(touch_s / 0.1); ++i) {
                ::usleep(100'000);
                ::futimens(fd, nullptr);
            }
            ::_exit(0);  // the lock goes with the process
        }
        char c;
        (void)!::read(ready[0], &c, 1);
        ::close(ready[0]);
        ::close(ready[1]);
    }
    ~LockHolder() {
        if (pid_ <= 0) return;
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
    }
    bool started() const { return pid_ > 0; }

private:
    pid_t pid_ = -1;
};

/// keep_waiting for a wait that must end by itself: stops it after `limit_s`
/// (the wait then throws Cancelled, failing the test instead of hanging it).
std::function<bool()> give_up_after(double limit_s) {
    const auto t0 = Clock::now();
    return [=] { return seconds_since(t0) < limit_s; };
}

TEST(BedFileLock, AStoppedHolderDelaysAWaiterByTheStaleTimeAtMost) {
    TempDir dir;
    const std::string path = dir.file("bed.lock");
    LockHolder stopped(path, 0);
    ASSERT_TRUE(stopped.started());
    const double stale_s = 1.0;
    const auto t0 = Clock::now();
    std::unique_ptr<service::BedFileLock> lock;
    ASSERT_NO_THROW(lock = std::make_unique<service::BedFileLock>(path, stale_s, give_up_after(20)))
        << "the wait did not end within 20 s";
    const double waited_s = seconds_since(t0);
    EXPECT_FALSE(lock->held());  // the stopped process still holds it
    // the stale time, plus a poll and the scheduling of a loaded machine
    EXPECT_LT(waited_s, stale_s + 1.0);
    EXPECT_GE(waited_s, stale_s - service::BedFileLock::kPoll_s);
}

TEST(BedFileLock, AWaiterWaitsForAHolderThatKeepsTouchingThenTakesTheLock) {
    TempDir dir;
    const std::string path = dir.file("bed.lock");
    const double busy_s = 2.0;
    LockHolder busy(path, busy_s);
    ASSERT_TRUE(busy.started());
    const auto t0 = Clock::now();
    service::BedFileLock lock(path, /*stale_s=*/1.0, give_up_after(20));
    EXPECT_TRUE(lock.held());
    EXPECT_GE(seconds_since(t0), busy_s - 0.3);  // it waited for the holder's end, past the stale time
}

TEST(BedSupply, ABedWhoseBuilderIsStoppedIsBuiltHereAndCachedForTheNext) {
    const auto decoded = schema::decode_study(tiny_study());
    ASSERT_TRUE(decoded.ok());
    const solver::Study& study = *decoded.value;
    TempDir dir;
    service::BedSupplyOptions options{dir.file("beds"), /*lock_stale_s=*/1.0};
    const solver::BedCache cache(options.cache_dir);
    const std::string path = cache.path_for(solver::bed_key(study.snow, study.bed, study.bed.seed));
    std::filesystem::create_directories(options.cache_dir);
    LockHolder stopped(path + ".lock", 0);
    ASSERT_TRUE(stopped.started());
    solver::SnowBed bed;
    ASSERT_NO_THROW(bed = service::supply_bed(options, study.snow, study.bed, study.bed.seed, give_up_after(120), {}))
        << "the bed was not built past the stopped builder";
    EXPECT_GT(bed.particles.size(), 0u);
    ASSERT_TRUE(std::filesystem::exists(path));
    // the next worker loads the file, still past the stopped builder: the same bed
    const solver::SnowBed again =
        service::supply_bed(options, study.snow, study.bed, study.bed.seed, give_up_after(20), {});
    EXPECT_EQ(again.key, bed.key);
    EXPECT_EQ(again.particles.position_m, bed.particles.position_m);
    // no private file left beside it
    for (const auto& e : std::filesystem::directory_iterator(options.cache_dir))
        EXPECT_EQ(e.path().string().find(".private."), std::string::npos) << e.path();
}

}  // namespace
}  // namespace snowdem::test
