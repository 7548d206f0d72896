// A flexible board's outputs through the store, on each backend: the
// samples' bend and twist and the run's pressure profile come back as they
// were written, and go with their run.
#include "store_backend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace snowdem::test {
namespace {

using FlexResults = StoreBackend;

service::RunResults flexible_results(double scale) {
    service::RunResults r;
    for (int i = 0; i < 40; ++i) {
        solver::Sample s;
        s.t_s = 0.001 * i;
        s.bend_m = scale * (-2.5e-3 + 1e-4 * i);  // reverse camber growing towards flat
        s.twist_rad = scale * 0.01 * std::sin(0.3 * i);
        r.record.samples.push_back(s);
    }
    solver::PressureProfile& p = r.record.pressure;
    for (int k = 0; k < 5; ++k) {
        p.x_m.push_back(-0.6 + 0.3 * k);
        p.base_N_m.push_back(scale * (100.0 + 37.5 * k));
        p.edge_N_m.push_back(scale * 1.25 * k * k);
    }
    p.samples = 17;
    r.record.summary.version = "test";
    return r;
}

TEST_P(FlexResults, BendTwistAndPressureProfileComeBackAsWritten) {
    auto& q = store();
    enqueue_runs(q, 1);
    const auto job = q.claim("w1", 10);
    ASSERT_TRUE(job);
    const service::RunResults written = flexible_results(1.0);
    ASSERT_TRUE(q.succeed(*job, "w1", written));
    EXPECT_EQ(count("pressure_profiles", "run_id = 1"), 5);

    const auto rec = q.read_record(1, true);
    ASSERT_TRUE(rec);
    ASSERT_EQ(rec->samples.size(), written.record.samples.size());
    for (std::size_t i = 0; i < rec->samples.size(); ++i) {
        // REAL and double precision keep a double's bits
        EXPECT_EQ(rec->samples[i].bend_m, written.record.samples[i].bend_m) << "sample " << i;
        EXPECT_EQ(rec->samples[i].twist_rad, written.record.samples[i].twist_rad) << "sample " << i;
    }
    const solver::PressureProfile& p = rec->pressure;
    EXPECT_EQ(p.x_m, written.record.pressure.x_m);
    EXPECT_EQ(p.base_N_m, written.record.pressure.base_N_m);
    EXPECT_EQ(p.edge_N_m, written.record.pressure.edge_N_m);
    EXPECT_EQ(p.samples, 17);

    // without the samples the profile still comes
    const auto summary_only = q.read_record(1, false);
    ASSERT_TRUE(summary_only);
    EXPECT_TRUE(summary_only->samples.empty());
    EXPECT_EQ(summary_only->pressure.base_N_m, written.record.pressure.base_N_m);
}

TEST_P(FlexResults, ARunWithoutAProfileReadsBackNone) {
    auto& q = store();
    enqueue_runs(q, 1);
    const auto job = q.claim("w1", 10);
    ASSERT_TRUE(job);
    service::RunResults rigid;
    rigid.record.samples.resize(3);  // a rigid board: bend and twist 0
    rigid.record.summary.version = "test";
    ASSERT_TRUE(q.succeed(*job, "w1", rigid));
    const auto rec = q.read_record(1, true);
    ASSERT_TRUE(rec);
    ASSERT_EQ(rec->samples.size(), 3u);
    EXPECT_EQ(rec->samples[2].bend_m, 0.0);
    EXPECT_EQ(rec->samples[2].twist_rad, 0.0);
    EXPECT_TRUE(rec->pressure.x_m.empty());
    EXPECT_EQ(rec->pressure.samples, 0);
}

TEST_P(FlexResults, DeletingTheRunDeletesItsProfile) {
    auto& q = store();
    enqueue_runs(q, 1);
    const auto job = q.claim("w1", 10);
    ASSERT_TRUE(job);
    ASSERT_TRUE(q.succeed(*job, "w1", flexible_results(1.0)));
    ASSERT_EQ(count("pressure_profiles"), 5);
    ASSERT_TRUE(q.delete_run(1));
    EXPECT_EQ(count("pressure_profiles"), 0);
}

INSTANTIATE_TEST_SUITE_P(Backends, FlexResults, ::testing::ValuesIn(test_backends()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace snowdem::test
