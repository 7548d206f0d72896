// A bonded bed: its bonds formed when it settled, kept by its checkpoint,
// named by its key, and holding the bed at rest under gravity.
#include "solver/active_region.h"
#include "solver/bonds/bond_set.h"
#include "solver/dem_world.h"
#include "solver/snow_bed.h"
#include "solver/time_step.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <vector>

namespace snowdem {
namespace {

solver::SnowParams bonded_snow() {
    solver::SnowParams s;
    s.normal_stiffness_N_m = 1e4;  // soft: a quick settle
    s.bond_radius_ratio = 0.5;
    s.bond_normal_stiffness_N_m3 = 1e8;
    s.bond_shear_stiffness_N_m3 = 4e7;
    return s;
}

solver::BedParams small_bed() {
    solver::BedParams b;
    b.length_m = 0.4;
    b.width_m = 0.3;
    b.layers = 3;
    return b;
}

const solver::SnowBed& bonded_bed() {
    static const solver::SnowBed bed = solver::build_bed(bonded_snow(), small_bed(), 5);
    return bed;
}

double distance(const solver::Particles& p, std::uint32_t i, std::uint32_t j) {
    double d2 = 0;
    for (int c = 0; c < 3; ++c) d2 += std::pow(p.position_m[3 * i + c] - p.position_m[3 * j + c], 2);
    return std::sqrt(d2);
}

TEST(BondSet, ABondBetweenTwoSleepersIsSkippedAndKeepsItsSprings) {
    // a row of three touching spheres, 0-1 and 1-2 bonded, both bonds
    // stretched by 0.1 mm: 0 and 1 asleep, 2 awake
    const solver::SnowParams snow = bonded_snow();
    const double r = 0.01, m = solver::sphere_mass(snow, 2 * r);
    solver::Particles p;
    for (int k = 0; k < 3; ++k) p.add(2 * r * k, 0, 0, r, m, solver::kMobile);
    solver::BondSet set;
    set.bonds = solver::form_bonds(p, snow.bond_gap_m);
    ASSERT_EQ(set.bonds.size(), 2u);
    p.position_m[0] -= 1e-4;
    p.position_m[6] += 1e-4;
    const std::vector<double> w(3, 1 / m);
    const solver::BondParams params = solver::bond_params(snow);
    const std::vector<std::uint8_t> awake = {solver::kAsleep, solver::kAsleep, solver::kAwake};
    const solver::BondState before = set.bonds[0];
    solver::bond_loads(params, 1e-6, p, w, awake, set);
    for (int c = 0; c < 6; ++c) EXPECT_EQ(set.load[c], 0.0) << c;  // 0 touches only sleepers
    EXPECT_EQ(std::memcmp(&set.bonds[0], &before, sizeof before), 0);
    EXPECT_LT(set.load[6 * 2], 0.0);  // the stretched 1-2 bond pulls 2 back towards 1
    // awake, the 0-1 bond pulls 0 towards 1 (k A stretch)
    solver::bond_loads(params, 1e-6, p, w, {}, set);
    const double area = std::numbers::pi * std::pow(snow.bond_radius_ratio * r, 2);
    EXPECT_NEAR(set.load[0], snow.bond_normal_stiffness_N_m3 * area * 1e-4, 1e-6 * set.load[0]);
}

TEST(BondedBed, BondsEveryTouchingPairAndNoFartherOne) {
    const auto& bed = bonded_bed();
    const auto& p = bed.particles;
    ASSERT_FALSE(bed.bonds.empty());
    for (const auto& b : bed.bonds) {
        ASSERT_LT(b.i, b.j);
        EXPECT_EQ(b.broken, 0u);
        EXPECT_DOUBLE_EQ(b.rest_distance_m, distance(p, b.i, b.j));  // formed unstressed
        EXPECT_LT(b.rest_distance_m - p.radius_m[b.i] - p.radius_m[b.j], bed.snow.bond_gap_m);
        EXPECT_FALSE(p.flag[b.i] == solver::kFixed && p.flag[b.j] == solver::kFixed);
    }
    // every contact of the settled bed that still overlaps is bonded
    long overlapping = 0, bonded = 0;
    for (const auto& c : bed.contacts) {
        if (distance(p, c.i, c.j) >= p.radius_m[c.i] + p.radius_m[c.j]) continue;
        ++overlapping;
        for (const auto& b : bed.bonds) bonded += b.i == c.i && b.j == c.j;
    }
    EXPECT_GT(overlapping, 0);
    EXPECT_EQ(bonded, overlapping);
}

TEST(BondedBed, CheckpointKeepsItsBonds) {
    const auto& bed = bonded_bed();
    const auto dir = std::filesystem::temp_directory_path() / ("snowdem-bonded-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "bed.bin").string();
    solver::save_bed(bed, path);
    const solver::SnowBed back = solver::load_bed(path);
    std::filesystem::remove_all(dir);
    ASSERT_EQ(back.bonds.size(), bed.bonds.size());
    EXPECT_EQ(std::memcmp(back.bonds.data(), bed.bonds.data(), bed.bonds.size() * sizeof(solver::BondState)), 0);
    EXPECT_EQ(back.snow.bond_radius_ratio, bed.snow.bond_radius_ratio);
}

TEST(BondedBed, KeyNamesTheBondsOnlyWhereTheSnowIsBonded) {
    const auto b = small_bed();
    solver::SnowParams powder;
    solver::SnowParams other_bond_material = powder;
    other_bond_material.bond_tensile_strength_Pa *= 2;
    EXPECT_EQ(solver::bed_key(powder, b, 1), solver::bed_key(other_bond_material, b, 1));
    const auto s = bonded_snow();
    auto stronger = s;
    stronger.bond_tensile_strength_Pa *= 2;
    EXPECT_NE(solver::bed_key(s, b, 1), solver::bed_key(stronger, b, 1));
    auto unbonded = s;
    unbonded.bond_radius_ratio = 0;
    EXPECT_NE(solver::bed_key(s, b, 1), solver::bed_key(unbonded, b, 1));
}

// Under gravity on the slope the bonds hold the settled bed still: none
// breaks and the bonded snow inside the edges stays slower than 1 mm/s after 0.05 s.
TEST(BondedBed, RestsUnderItsBonds) {
    const auto& bed = bonded_bed();
    solver::DemConfig cfg;
    cfg.particle = solver::particle_contact_params(bed.snow);
    cfg.board = solver::board_contact_params(bed.snow);
    cfg.bond = solver::bond_params(bed.snow);
    const double theta = bed.bed.slope_angle_rad;
    cfg.gravity_m_s2 = 9.81 * Eigen::Vector3d(std::sin(theta), 0, -std::cos(theta));
    cfg.dt_s = solver::shortest_contact_time(bed.snow) / 20;
    cfg.skin_m = 0.002;
    solver::DemState s;
    s.particles = bed.particles;
    s.neighbors = solver::neighbor_list_from_contacts(s.particles.size(), bed.contacts);
    s.bonds.bonds = bed.bonds;
    solver::dem_initialize(cfg, s);
    solver::dem_steps(cfg, s, static_cast<long>(0.05 / cfg.dt_s));
    EXPECT_EQ(s.bonds.broke_count, 0);
    EXPECT_EQ(solver::intact_count(s.bonds.bonds), static_cast<long>(bed.bonds.size()));
    // the bonded snow 5 cm inside the open sides (the edges, bonded as they
    // slumped, ring a while; a sphere that rolled off has no bond and falls)
    std::vector<bool> held(s.particles.size(), false);
    for (const auto& b : bed.bonds) held[b.i] = held[b.j] = true;
    const double edge = 0.05;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        const double x = s.particles.position_m[3 * i], y = s.particles.position_m[3 * i + 1];
        held[i] = held[i] && x > edge && x < bed.bed.length_m - edge && std::abs(y) < bed.bed.width_m / 2 - edge;
    }
    double fastest = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i)
        for (int c = 0; c < 3 && held[i]; ++c) fastest = std::max(fastest, std::abs(s.particles.velocity_m_s[3 * i + c]));
    EXPECT_LT(fastest, 1e-3);
}

}  // namespace
}  // namespace snowdem
