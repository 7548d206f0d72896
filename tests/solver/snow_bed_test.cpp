#include "solver/dem_world.h"
#include "solver/snow_bed.h"
#include "solver/stepped_rows.h"
#include "solver/time_step.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>

namespace snowdem {
namespace {

// A small, quick bed: 0.8 m x 0.4 m, 3 layers of 20 mm, soft snow.
solver::BedParams small_bed() {
    solver::BedParams b;
    b.length_m = 0.8;
    b.width_m = 0.4;
    b.layers = 3;
    return b;
}

solver::SnowParams soft_snow() {
    solver::SnowParams s;
    s.normal_stiffness_N_m = 1e4;
    return s;
}

const solver::SnowBed& shared_bed() {
    static const solver::SnowBed bed = solver::build_bed(soft_snow(), small_bed(), 3);
    return bed;
}

TEST(SnowBed, BuildsTheEstimatedNumberOfParticles) {
    const auto est = solver::estimate_particle_count(soft_snow(), small_bed());
    const auto& bed = shared_bed();
    EXPECT_EQ(static_cast<long>(bed.particles.count(solver::kFixed)), est.fixed);
    // some spill over the open edges while settling (and are dropped)
    EXPECT_LE(static_cast<long>(bed.particles.count(solver::kMobile)), est.mobile);
    EXPECT_GT(static_cast<long>(bed.particles.count(solver::kMobile)), 0.9 * est.mobile);
    EXPECT_EQ(bed.particles.count(solver::kLost), 0u);
    EXPECT_FALSE(bed.contacts.empty());
}

TEST(SnowBed, SettledBedIsAtRestAwayFromItsOpenEdges) {
    const auto& bed = shared_bed();
    // three layers of ~20 mm on a ~20 mm base: the surface sits 60-90 mm up
    EXPECT_GT(bed.surface_height_m, 0.06);
    EXPECT_LT(bed.surface_height_m, 0.09);
    solver::DemConfig cfg;
    cfg.particle = solver::particle_contact_params(bed.snow);
    cfg.board = solver::board_contact_params(bed.snow);
    const double th = bed.bed.slope_angle_rad;
    cfg.gravity_m_s2 = 9.81 * Eigen::Vector3d(std::sin(th), 0, -std::cos(th));
    cfg.dt_s = solver::shortest_contact_time(bed.snow) / 20;
    cfg.skin_m = 0.002;
    solver::DemState s;
    s.particles = bed.particles;
    solver::dem_initialize(cfg, s);
    while (s.t_s < 0.05) solver::dem_step(cfg, s);
    // away from the open edges (which slump for a while) the snow stays put:
    // median displacement under 0.1 mm, 95th percentile under 1 mm in 0.05 s
    std::vector<double> moved;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        const double x = bed.particles.position_m[3 * i], y = bed.particles.position_m[3 * i + 1];
        if (bed.particles.flag[i] != solver::kMobile || x < 0.15 || x > 0.65 || std::abs(y) > 0.1) continue;
        double d2 = 0;
        for (int d = 0; d < 3; ++d) {
            const double dx = s.particles.position_m[3 * i + d] - bed.particles.position_m[3 * i + d];
            d2 += dx * dx;
        }
        moved.push_back(std::sqrt(d2));
    }
    ASSERT_GT(moved.size(), 100u);
    std::sort(moved.begin(), moved.end());
    EXPECT_LT(moved[moved.size() / 2], 1e-4);
    EXPECT_LT(moved[moved.size() * 95 / 100], 1e-3);
}

TEST(SnowBed, CheckpointReloadsBitIdentically) {
    const auto& bed = shared_bed();
    const auto dir = std::filesystem::temp_directory_path() / ("snowdem-bed-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "bed.bin").string();
    solver::save_bed(bed, path);
    const solver::SnowBed back = solver::load_bed(path);
    EXPECT_EQ(back.key, bed.key);
    EXPECT_EQ(back.particles.position_m, bed.particles.position_m);
    EXPECT_EQ(back.particles.velocity_m_s, bed.particles.velocity_m_s);
    EXPECT_EQ(back.particles.radius_m, bed.particles.radius_m);
    EXPECT_EQ(back.particles.flag, bed.particles.flag);
    ASSERT_EQ(back.contacts.size(), bed.contacts.size());
    for (std::size_t k = 0; k < bed.contacts.size(); ++k) {
        EXPECT_EQ(back.contacts[k].i, bed.contacts[k].i);
        EXPECT_EQ(back.contacts[k].spring_m[0], bed.contacts[k].spring_m[0]);
    }
    EXPECT_EQ(back.surface_height_m, bed.surface_height_m);
    // a truncated file is refused
    std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
    EXPECT_THROW(solver::load_bed(path), std::runtime_error);
    std::filesystem::remove_all(dir);
}

// The same bed is the same file, byte for byte, whatever the padding bytes of
// its parameter structs held (BedParams has four after `layers`): a bed
// cache's files can be compared by checksum.
TEST(SnowBed, TheSameBedWritesTheSameBytes) {
    const auto& bed = shared_bed();
    const auto dir = std::filesystem::temp_directory_path() / ("snowdem-bed-bytes-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::vector<std::string> bytes;
    for (const unsigned char fill : {0x00, 0xa5}) {
        solver::SnowBed copy = bed;
        // BedParams as if built in memory that held `fill`: default-initialised
        // in place (its padding keeps the fill), then set member by member
        alignas(solver::BedParams) unsigned char raw[sizeof(solver::BedParams)];
        std::memset(raw, fill, sizeof raw);
        auto* params = new (raw) solver::BedParams;
        params->slope_angle_rad = bed.bed.slope_angle_rad;
        params->length_m = bed.bed.length_m;
        params->width_m = bed.bed.width_m;
        params->layers = bed.bed.layers;
        params->seed = bed.bed.seed;
        params->settle_max_time_s = bed.bed.settle_max_time_s;
        params->settle_kinetic_energy_J = bed.bed.settle_kinetic_energy_J;
        std::memcpy(static_cast<void*>(&copy.bed), raw, sizeof raw);
        const std::string path = (dir / ("bed-" + std::to_string(fill) + ".bin")).string();
        solver::save_bed(copy, path);
        std::ifstream in(path, std::ios::binary);
        bytes.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    std::filesystem::remove_all(dir);
    ASSERT_FALSE(bytes[0].empty());
    EXPECT_EQ(bytes[0].size(), bytes[1].size());
    EXPECT_TRUE(bytes[0] == bytes[1]) << "the bed files differ in their padding bytes";
}

TEST(SnowBed, KeyDependsOnEverythingButBoardFriction) {
    const auto s = soft_snow();
    const auto b = small_bed();
    const std::string k = solver::bed_key(s, b, 1);
    EXPECT_EQ(k, solver::bed_key(s, b, 1));
    EXPECT_NE(k, solver::bed_key(s, b, 2));
    auto s2 = s;
    s2.normal_stiffness_N_m *= 2;
    EXPECT_NE(k, solver::bed_key(s2, b, 1));
    auto b2 = b;
    b2.layers = 4;
    EXPECT_NE(k, solver::bed_key(s, b2, 1));
    auto s3 = s;
    s3.friction_board = 0.2;
    EXPECT_EQ(k, solver::bed_key(s3, b, 1));
}

// A bed key names one bed on every machine: the settling's force pass is
// split into kBedForceBlocks blocks whatever the thread count.
TEST(SnowBed, ThreadCountDoesNotChangeTheBed) {
    solver::BedParams b = small_bed();
    b.length_m = 1.2;  // above kParallelMin particles, so the steps run in blocks
    b.width_m = 0.6;
    b.settle_max_time_s = 0.15;
    const int before = omp_get_max_threads();
    std::vector<solver::SnowBed> beds;
    for (int threads : {1, 2, 3}) {
        omp_set_num_threads(threads);
        beds.push_back(solver::build_bed(soft_snow(), b, 4));
    }
    omp_set_num_threads(before);
    ASSERT_GT(beds[0].particles.size(), solver::kParallelMin);
    for (std::size_t k = 1; k < beds.size(); ++k) {
        EXPECT_EQ(beds[k].particles.position_m, beds[0].particles.position_m) << k + 1 << " threads";
        EXPECT_EQ(beds[k].particles.flag, beds[0].particles.flag) << k + 1 << " threads";
        ASSERT_EQ(beds[k].contacts.size(), beds[0].contacts.size()) << k + 1 << " threads";
        for (std::size_t c = 0; c < beds[0].contacts.size(); ++c) {
            const auto &x = beds[k].contacts[c], &y = beds[0].contacts[c];
            ASSERT_TRUE(x.i == y.i && x.j == y.j && std::equal(x.spring_m, x.spring_m + 3, y.spring_m))
                << k + 1 << " threads, contact " << c;
        }
    }
}

TEST(SnowBed, SameSeedGivesTheSameBed) {
    const auto again = solver::build_bed(soft_snow(), small_bed(), 3);
    EXPECT_EQ(again.particles.position_m, shared_bed().particles.position_m);
}

}  // namespace
}  // namespace snowdem
