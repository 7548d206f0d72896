// Settled beds through the store: two workers that need the same bed build it
// once (on SQLite the workers of one host, through its bed files; on
// PostgreSQL workers on two hosts, through the store), and a builder that
// holds the store's lock but went silent is given up on.
#include "store_backend.h"

#include "schema/scenario_codec.h"
#include "service/worker/bed_supply.h"

#include <atomic>
#include <chrono>
#include <thread>

namespace snowdem::test {
namespace {

struct Supplied {
    solver::SnowBed bed;
    bool built = false;  ///< the bed was settled here (a load reports no progress)
};

Supplied supply(const service::BedSupplyOptions& options, const solver::Study& study) {
    Supplied out;
    solver::Observer observer;
    observer.on_progress = [&](const solver::Progress&) {
        out.built = true;
        return true;
    };
    const auto t0 = std::chrono::steady_clock::now();
    const auto within_a_minute = [&] { return std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60); };
    out.bed = service::supply_bed(options, study.snow, study.bed, study.bed.seed, within_a_minute, observer);
    return out;
}

class SharedBeds : public StoreBackend {};

solver::Study tiny() {
    const auto decoded = schema::decode_study(tiny_study());
    if (!decoded.ok()) throw std::runtime_error("tiny_study does not decode");
    return *decoded.value;
}

TEST_P(SharedBeds, TwoWorkersNeedingTheSameBedBuildItOnce) {
    const solver::Study study = tiny();
    const bool shared = store().shares_beds();
    EXPECT_EQ(shared, GetParam() == "postgresql");
    TempDir host_a, host_b;
    // SQLite: two workers of one host (one --bed-cache); PostgreSQL: one worker on each of two hosts
    const service::BedSupplyOptions a{host_a.path(), 60, spec()};
    const service::BedSupplyOptions b{shared ? host_b.path() : host_a.path(), 60, spec()};
    Supplied from_a, from_b;
    std::thread ta([&] { from_a = supply(a, study); });
    std::thread tb([&] { from_b = supply(b, study); });
    ta.join();
    tb.join();
    EXPECT_NE(from_a.built, from_b.built) << "built by " << (from_a.built + from_b.built) << " workers";
    ASSERT_GT(from_a.bed.particles.size(), 0u);
    EXPECT_EQ(from_a.bed.key, from_b.bed.key);
    EXPECT_EQ(from_a.bed.particles.position_m, from_b.bed.particles.position_m);
    if (!shared) return;
    EXPECT_EQ(count("beds"), 1);
    EXPECT_EQ(count("bed_builds"), 0);  // the builder's mark goes with its lock
    // a third host loads it from the store, without building
    TempDir host_c;
    const Supplied from_c = supply({host_c.path(), 60, spec()}, study);
    EXPECT_FALSE(from_c.built);
    EXPECT_EQ(from_c.bed.particles.position_m, from_a.bed.particles.position_m);
}

TEST_P(SharedBeds, ABedBuilderSilentPastTheStaleTimeIsGivenUpOn) {
    if (!store().shares_beds()) GTEST_SKIP() << "this backend's beds are files (BedFileLock's tests)";
    const solver::Study study = tiny();
    const std::string key = solver::bed_key(study.snow, study.bed, study.bed.seed);
    // a worker that took the build lock, touched once, then stopped (its connection stays open)
    auto stopped = open();
    ASSERT_TRUE(stopped->try_lock_bed(key));
    stopped->touch_bed_build(key, "stopped");
    EXPECT_FALSE(open()->try_lock_bed(key));  // the lock is store-wide
    TempDir host;
    const double stale_s = 1.0;
    const auto t0 = std::chrono::steady_clock::now();
    Supplied here;
    ASSERT_NO_THROW(here = supply({host.path(), stale_s, spec()}, study)) << "still waiting on the stopped builder";
    const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_TRUE(here.built);
    EXPECT_GE(took_s, stale_s);
    EXPECT_EQ(count("beds"), 1);  // stored for the others
}

INSTANTIATE_TEST_SUITE_P(Backends, SharedBeds, ::testing::ValuesIn(test_backends()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace snowdem::test
