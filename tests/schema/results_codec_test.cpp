// Results as CSV, JSON and a terminal table.
#include "schema/results_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace snowdem::schema {
namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

solver::RunRecord record(int samples) {
    solver::RunRecord r;
    r.board_name = "R5";
    for (int k = 0; k < samples; ++k) {
        solver::Sample s;
        s.t_s = k * 1e-3;
        s.position_m = {1.0 + k * 1e-3, 0.123456789012 * k, -0.01};
        s.attack_angle_rad = -kPi / 36;  // -5 deg
        s.edge_angle_rad = kPi / 30;     // 6 deg
        s.contacts = 300 + k;
        r.samples.push_back(s);
    }
    for (int k = 0; k < 3; ++k) {
        solver::AverageBin b;
        b.t_start_s = 0.1 * k;
        b.t_end_s = 0.1 * (k + 1);
        b.snow_force_N = {1, -2, 600};
        b.samples = 100;
        r.averages.push_back(b);
    }
    return r;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
    return out;
}

TEST(ResultsCodec, TimeseriesCsvHeaderIsExactlyAsDocumented) {
    const auto l = lines(timeseries_csv(record(2)));
    ASSERT_FALSE(l.empty());
    EXPECT_EQ(l[0],
              "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,roll_deg,pitch_deg,yaw_deg,F_X_N,F_Y_N,F_Z_N,f_x_N,f_y_N,f_z_N,"
              "attack_angle_deg,edge_angle_deg,contacts,qw,qx,qy,qz,wx_radps,wy_radps,wz_radps,T_X_Nm,T_Y_Nm,T_Z_Nm,"
              "bend_m,twist_deg");
}

TEST(ResultsCodec, TimeseriesCsvHasOneRowPerSample) {
    for (int n : {0, 1, 1200}) {
        const auto l = lines(timeseries_csv(record(n)));
        ASSERT_EQ(l.size(), static_cast<std::size_t>(n) + 1) << n;
        for (std::size_t k = 1; k < l.size(); ++k) ASSERT_EQ(cells(l[k]).size(), 31u) << l[k];
    }
}

TEST(ResultsCodec, TimeseriesCsvWritesDegreesIntegersAndNineDigits) {
    const auto l = lines(timeseries_csv(record(3)));
    const auto c = cells(l[3]);
    EXPECT_EQ(c[0], "0.002");
    EXPECT_EQ(c[2], "0.246913578");  // 9 significant digits of 0.246913578024
    EXPECT_NEAR(std::stod(c[16]), -5.0, 1e-7);  // attack angle in degrees
    EXPECT_NEAR(std::stod(c[17]), 6.0, 1e-7);
    EXPECT_EQ(c[18], "302");
    EXPECT_EQ(c[19], "1");  // qw of the identity
}

TEST(ResultsCodec, AveragesCsvHeaderAndRows) {
    const auto l = lines(averages_csv(record(1)));
    ASSERT_EQ(l.size(), 4u);
    EXPECT_EQ(l[0], "t_start_s,t_end_s,F_X_N,F_Y_N,F_Z_N,f_x_N,f_y_N,f_z_N,attack_angle_deg,edge_angle_deg,y_m,samples");
    EXPECT_EQ(l[2], "0.1,0.2,1,-2,600,0,0,0,0,0,0,100");
}

// a row a bin, the total the base's plus the edges'
TEST(ResultsCodec, PressureProfileCsvHasABinARowAndItsTotal) {
    solver::RunRecord r;
    r.pressure.x_m = {-0.5, 0.0, 0.5};
    r.pressure.base_N_m = {100, 250.5, 0};
    r.pressure.edge_N_m = {0, 4, 12};
    r.pressure.samples = 7;
    const auto l = lines(pressure_profile_csv(r));
    ASSERT_EQ(l.size(), 4u);
    EXPECT_EQ(l[0], "x_m,base_N_m,edge_N_m,total_N_m");
    EXPECT_EQ(l[2], "0,250.5,4,254.5");
    EXPECT_EQ(l[3], "0.5,0,12,12");
    const json j = encode_pressure_profile(r.pressure);
    EXPECT_EQ(j["samples"], 7);
    EXPECT_EQ(j["edge_N_m"][2], 12.0);
}

TEST(ResultsCodec, TimeseriesJsonHasTheCsvColumnsAndRows) {
    const solver::RunRecord r = record(5);
    const json j = timeseries_json(r);
    ASSERT_EQ(j["columns"].size(), 31u);
    EXPECT_EQ(j["columns"][0], "t_s");
    EXPECT_EQ(j["columns"][18], "contacts");
    ASSERT_EQ(j["rows"].size(), 5u);
    EXPECT_EQ(j["rows"][4][18], 304);
    EXPECT_TRUE(j["rows"][4][18].is_number_integer());
    EXPECT_DOUBLE_EQ(j["rows"][4][2].get<double>(), r.samples[4].position_m.y());
    const json a = averages_json(r);
    EXPECT_EQ(a["columns"].size(), 12u);
    EXPECT_EQ(a["rows"].size(), 3u);
}

TEST(ResultsCodec, SummaryWritesNullForInfiniteTurnRadiusAndDegrees) {
    solver::RunSummary s;
    s.turn_radius_m = std::numeric_limits<double>::infinity();
    s.mean_attack_angle_rad = -kPi / 18;
    s.mean_edge_angle_rad = kPi / 20;
    s.skid = true;
    s.seed = 7;
    s.version = "0.1.0";
    json j = encode_summary(s);
    EXPECT_TRUE(j["turn_radius_m"].is_null()) << j.dump();
    EXPECT_NEAR(j["mean_attack_angle_deg"].get<double>(), -10.0, 1e-12);
    EXPECT_NEAR(j["mean_edge_angle_deg"].get<double>(), 9.0, 1e-12);
    EXPECT_EQ(j["skid"], "skid");
    EXPECT_TRUE(j["left_slope_t_s"].is_null());
    EXPECT_EQ(j["seed"], 7);
    for (const char* key : {"final_lateral_m", "max_lateral_m", "max_abs_force_Y_N", "sink_m", "left_slope", "steps",
                            "particles", "wall_s", "particle_steps_per_s", "version"})
        EXPECT_TRUE(j.contains(key)) << key;
    s.turn_radius_m = 12.5;
    s.skid = false;
    s.left_slope = true;
    s.left_slope_t_s = 0.9;
    j = encode_summary(s);
    EXPECT_EQ(j["turn_radius_m"].get<double>(), 12.5);
    EXPECT_EQ(j["skid"], "carve");
    EXPECT_EQ(j["left_slope_t_s"].get<double>(), 0.9);
}

std::vector<solver::BoardStats> table() {
    solver::BoardStats a;
    a.board_name = "straight";
    a.final_lateral_m = {0.2281, 0.0045, 3, 0.2169, 0.2393};
    a.turn_radius_m = {std::numeric_limits<double>::infinity(), 0, 3};
    a.sink_m = {0.031, 0.002, 3, 0.026, 0.036};
    solver::BoardStats b = a;
    b.board_name = "R5";
    b.final_lateral_m = {0.2884, 0.0012, 3, 0.2854, 0.2914};
    b.turn_radius_m = {6.25, 0.5, 3, 5.01, 7.49};
    b.mean_attack_angle_deg = {-6.8, 0.4, 3, -7.79, -5.81};
    b.left_slope_count = 1;
    return {a, b};
}

TEST(ResultsCodec, TableEncodesStatsWithNullForInfinite) {
    const json j = encode_table(table());
    ASSERT_EQ(j.size(), 2u);
    EXPECT_EQ(j[0]["board"], "straight");
    EXPECT_TRUE(j[0]["turn_radius_m"]["mean"].is_null());
    EXPECT_EQ(j[1]["turn_radius_m"]["mean"].get<double>(), 6.25);
    EXPECT_EQ(j[1]["final_lateral_m"]["stddev"].get<double>(), 0.0012);
    EXPECT_EQ(j[1]["final_lateral_m"]["n"], 3);
    EXPECT_EQ(j[1]["final_lateral_m"]["ci95"], json::array({0.2854, 0.2914}));
    EXPECT_TRUE(j[0]["turn_radius_m"]["ci95"][0].is_null());  // no interval: null ends
    EXPECT_EQ(j[1]["left_slope_count"], 1);
    for (const char* key : {"max_lateral_m", "max_abs_force_Y_N", "mean_attack_angle_deg", "mean_edge_angle_deg", "sink_m"})
        EXPECT_TRUE(j[0].contains(key)) << key;
}

TEST(ResultsCodec, FormatTableAlignsOneLinePerBoard) {
    const std::string text = format_table(table());
    const auto l = lines(text);
    ASSERT_EQ(l.size(), 4u) << text;  // header, rule, two boards
    EXPECT_NE(l[0].find("final Y (m)"), std::string::npos) << text;
    EXPECT_NE(l[0].find("sink (mm)"), std::string::npos) << text;
    EXPECT_EQ(l[2].rfind("straight", 0), 0u) << text;
    // mean +- the half-width of its interval, not the spread
    EXPECT_NE(l[3].find("0.288 \u00b1 0.003"), std::string::npos) << text;
    EXPECT_NE(l[3].find("31.0 \u00b1 5.0"), std::string::npos) << text;  // sink in mm
    EXPECT_NE(l[2].find("inf"), std::string::npos) << text;
    EXPECT_NE(l[3].find("1/3"), std::string::npos) << text;
    // fixed width: every line as wide on screen (the ± is one column, two bytes)
    const auto width = [](const std::string& s) {
        std::size_t n = 0;
        for (unsigned char c : s) n += (c & 0xC0) != 0x80;
        return n;
    };
    for (const auto& line : l) EXPECT_EQ(width(line), width(l[0])) << text;
}

}  // namespace
}  // namespace snowdem::schema
