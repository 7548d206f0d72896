#pragma once
// What a run records (docs/model.md). All vectors in the global frame (X, Y
// horizontal, Z up, slope descending along +X) unless named board frame.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace snowdem::solver {

/// One output step.
struct Sample {
    double t_s = 0;
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();       ///< board centre, global (m)
    Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();     ///< global (m/s)
    Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  ///< body -> global
    Eigen::Vector3d roll_pitch_yaw_rad = Eigen::Vector3d::Zero();  ///< relative to the slope frame (rad)
    Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();  ///< global (rad/s)
    Eigen::Vector3d snow_force_N = Eigen::Vector3d::Zero();     ///< global F_X, F_Y, F_Z (N)
    Eigen::Vector3d snow_force_board_N = Eigen::Vector3d::Zero();  ///< board frame f_x, f_y, f_z (N)
    Eigen::Vector3d snow_torque_Nm = Eigen::Vector3d::Zero();   ///< about the centre, global (N m)
    double attack_angle_rad = 0;  ///< + when the nose points further into the turn (+Y) than the velocity
    double edge_angle_rad = 0;    ///< angle between board y and the slope plane (+ : +y edge down)
    int contacts = 0;             ///< particle-board contacts
    double bend_m = 0;            ///< a flexible board's centre deflection from the contact points' chord (+: centre up); 0 rigid (m)
    double twist_rad = 0;         ///< a flexible board's twist, nose contact point against the tail's; 0 rigid (rad)
    Eigen::Vector3d rider_position_m = Eigen::Vector3d::Zero();  ///< the rider at height's centre of mass, global; 0 without (m)
    double rider_lean_rad = 0;    ///< the rider at height's lean about the board's x axis from up (+: toward the +y edge); 0 without (rad)
};

/// The board's contact force along its length, averaged over the summary's
/// samples (t >= steering_end_s): the normal force per length of each bin,
/// as a pressure tape on a bench shows it, on the base and on the edges.
struct PressureProfile {
    std::vector<double> x_m;           ///< (bins) each bin's centre, body frame, tail to nose (m)
    std::vector<double> base_N_m;      ///< (bins) the base's normal force per length (N/m)
    std::vector<double> edge_N_m;      ///< (bins) the edges' (and rims') normal force per length (N/m)
    int samples = 0;                   ///< samples averaged
};

/// 0.1 s bin averages of the forces and angles.
struct AverageBin {
    double t_start_s = 0, t_end_s = 0;
    Eigen::Vector3d snow_force_N = Eigen::Vector3d::Zero();
    Eigen::Vector3d snow_force_board_N = Eigen::Vector3d::Zero();
    double attack_angle_rad = 0, edge_angle_rad = 0;
    double y_m = 0;  ///< mean lateral position (m)
    int samples = 0;
};

/// Summary metrics of one board on one bed.
struct RunSummary {
    double final_lateral_m = 0;     ///< Y(end) - Y(0) (m)
    double max_lateral_m = 0;       ///< max |Y - Y0| (m)
    double max_abs_force_Y_N = 0;   ///< max |F_Y| over 0.1 s averages (N)
    double mean_attack_angle_rad = 0;  ///< over t >= steering_end_s
    double mean_edge_angle_rad = 0;    ///< over t >= steering_end_s
    double sink_m = 0;              ///< mean depth of the base below the initial surface, t >= steering_end_s (m)
    double turn_radius_m = 0;       ///< 1 / mean path curvature, t >= steering_end_s (+ toward +Y); inf if straight
    bool skid = false;              ///< |mean attack angle| > skid threshold
    bool left_slope = false;
    double left_slope_t_s = 0;
    long steps = 0;
    long particles = 0;             ///< mobile particles
    double wall_s = 0;
    double particle_steps_per_s = 0;
    std::uint64_t seed = 0;
    std::string version;
};

/// Everything one run produces.
struct RunRecord {
    std::string board_name;
    int bed_index = 0;
    std::vector<Sample> samples;
    std::vector<AverageBin> averages;
    RunSummary summary;
    PressureProfile pressure;
};

}  // namespace snowdem::solver
