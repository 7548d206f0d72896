#pragma once
// Everything a user can set for one study, with the paper's values (or our
// calibration, where the paper published none) as defaults; docs/model.md
// gives each default's source. The JSON codec (schema/) and
// the store speak this struct; the solver reads it as const.
#include "flex/beam_properties.h"

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace snowdem::solver {

/// Snow particle material and contact law.
struct SnowParams {
    double particle_diameter_m = 0.020;    ///< mean sphere diameter (m)
    double diameter_spread = 0.10;         ///< uniform relative spread: d in [d(1-s), d(1+s)]
    double density_kg_m3 = 917.0;          ///< ice (kg/m^3)
    double normal_stiffness_N_m = 1.0e5;   ///< k_n (N/m)
    double tangential_stiffness_ratio = 2.0 / 7.0;  ///< k_t / k_n
    double restitution = 0.3;              ///< normal coefficient of restitution e
    double friction_particle = 0.3;        ///< Coulomb mu, particle-particle
    double friction_board = 0.1;           ///< Coulomb mu, particle-board
    double rolling_friction = 0.0;         ///< rolling resistance mu_r (dimensionless)
    // Bonds (solver/bonds/, Potyondy & Cundall 2004): formed when the bed has
    // settled, between spheres closer than bond_gap_m; none while
    // bond_radius_ratio is 0 (powder). The other defaults are soft groomed's.
    double bond_radius_ratio = 0.0;            ///< lambda: bond radius / smaller sphere's radius; 0: unbonded
    double bond_normal_stiffness_N_m3 = 1.0e9; ///< k_n per bond area ((N/m)/m^2)
    double bond_shear_stiffness_N_m3 = 4.0e8;  ///< k_s per bond area ((N/m)/m^2)
    double bond_tensile_strength_Pa = 2.0e6;   ///< sigma_c, peak rim tension that breaks a bond (Pa)
    double bond_shear_strength_Pa = 2.0e6;     ///< tau_c, peak rim shear that breaks a bond (Pa)
    double bond_gap_m = 1.0e-3;                ///< surfaces closer than this bond (m)
};

/// The slope and the snow bed laid on it.
struct BedParams {
    double slope_angle_rad = 10.0 * 3.14159265358979323846 / 180.0;  ///< theta (rad)
    double length_m = 4.0;   ///< bed length along the fall line (m)
    double width_m = 1.5;    ///< bed width across the slope (m)
    int layers = 5;          ///< particle layers deposited above the fixed base
    std::uint64_t seed = 1;  ///< random seed of the first bed (bed k uses seed + k)
    double settle_max_time_s = 1.0;               ///< damped settling stops after this at the latest (s)
    double settle_kinetic_energy_J = 1.0e-7;      ///< settled when mean KE per particle is below (J)
};

/// A torque held constant in board frame over [start_s, end_s).
struct TorqueSegment {
    double start_s = 0.0;                        ///< (s)
    double end_s = std::numeric_limits<double>::infinity();  ///< (s)
    Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();      ///< board frame (N m)
};

/// The rider holding an edge angle: a proportional-integral-derivative roll
/// torque, in the board frame, added to the torque program. Its target ramps from 0
/// at start_s to target_edge_angle_deg at start_s + ramp_s (solver/edge_control.h).
struct EdgeControl {
    bool enabled = false;                  ///< false: the open-loop torque program alone
    double target_edge_angle_deg = 30.0;   ///< held edge angle, + : the +y edge down (deg)
    double start_s = 0.0;                  ///< the target starts to ramp up (s)
    double ramp_s = 0.2;                   ///< ramp duration (s); 0: a step
    double stiffness_Nm_per_rad = 1000.0;  ///< roll torque per radian of edge-angle error (N m/rad)
    double damping_Nm_s_per_rad = 10.0;    ///< roll torque per rad/s of edge-angle rate (N m s/rad)
    double integral_Nm_per_rad_s = 20000.0; ///< roll torque per rad s of integrated error: no offset left (N m/(rad s))
    double max_torque_Nm = 300.0;          ///< the controller's torque is clamped to +/- this (N m)
};

/// The rider's centre of mass at its height (solver/rider_leg.h): on a
/// massless leg from the bindings' midpoint that leans about the board's long
/// axis, its weight and inertial force reaching the board through the
/// bindings. With run.edge_control the controller's roll torque is made by
/// the rider's lean, not applied to the board from outside.
struct RiderParams {
    bool at_height = false;      ///< false: the rider's load at the board's centre
    double com_height_m = 0.95;  ///< the centre of mass above the bindings' midpoint (m)
};

/// The board's flex: a beam along its length (solver/flex/). A profile left
/// empty is derived from the design (solver/flex/board_beam.h, fitted to
/// measured boards' modes). The rigid board is the default and the stiff limit.
struct BoardFlex {
    bool flexible = false;                 ///< false: the rigid board
    int elements = flex::kDefaultBeamElements;  ///< beam elements along the length
    double stiffness_scale = 1.0;          ///< multiplies EI(x) and GJ(x), given or derived (1)
    double bending_damping_ratio = 0.0045; ///< zeta of the first and third free-free bending modes (1)
    double torsion_damping_ratio = 0.008;  ///< zeta of the first and third free-free torsion modes (1)
    flex::ProfileTable bending_stiffness_Nm2;    ///< EI(x) (N m^2); empty: derived
    flex::ProfileTable torsional_stiffness_Nm2;  ///< GJ(x) (N m^2); empty: derived
    flex::ProfileTable mass_distribution;        ///< relative mass per length (1), scaled to board_mass_kg; empty: derived
    flex::ProfileTable camber_m;                 ///< unloaded base height z0(x), camber > 0 (m); empty: flat
};

/// One board design. sidecut_radius_m = infinity is straight.
struct BoardDesign {
    std::string name = "board";
    double length_m = 1.5;           ///< tip to tail (m)
    double width_m = 0.30;           ///< width at the contact points (m)
    double effective_edge_m = 1.2;   ///< L_e between nose and tail contact points (m)
    double sidecut_radius_m = std::numeric_limits<double>::infinity();  ///< R (m)
    double thickness_m = 0.010;      ///< base thickness (m)
    double kick_height_m = 0.030;    ///< rise of nose and tail tips above the base (m)
    double board_mass_kg = 3.3;      ///< (kg)
    double rider_mass_kg = 60.0;     ///< moves with the board's centre; a flexible board takes its load at the bindings (kg)
    double stance_width_m = 0.53;    ///< between the bindings' centres, a flexible board's rider loads (m)
    double stance_setback_m = 0.0;   ///< the bindings' midpoint behind the centre, towards the tail (m)
    Eigen::Vector3d inertia_kg_m2{0.02, 0.62, 0.65};  ///< body-frame principal inertia (kg m^2)
    BoardFlex flex;                  ///< rigid unless flex.flexible

    bool straight() const { return !(sidecut_radius_m < std::numeric_limits<double>::infinity()); }
};

/// The run: initial state, loads, time stepping, outputs.
struct RunParams {
    double duration_s = 0.6;              ///< simulated time (s): the turn's initiation, where the bed tells sidecuts apart
    double dt_s = 0.0;                    ///< time step (s); 0 derives it as t_c / 20
    double output_interval_s = 1.0e-3;    ///< sampling interval of the time series (s)
    double average_window_s = 0.1;        ///< bin width of the averages (s)
    double initial_speed_m_s = 1.0;       ///< down the fall line (m/s)
    double start_from_uphill_m = 1.0;     ///< board centre from the bed's uphill end (m)
    double skin_m = 0.0;                  ///< Verlet skin (m); 0 = 0.1 * mean diameter
    double speed_limit_m_s = 30.0;        ///< any speed above this is a numerical failure (m/s)
    double steering_end_s = 0.4;          ///< summary means are taken over t >= this (s)
    double skid_threshold_deg = 3.0;      ///< |mean attack angle| above this reads as a skid (deg)
    bool active_region = true;            ///< resting snow far from the board sleeps (JSON run.active_region); its agreement with full stepping: docs/validation.md
    double active_region_margin_m = 0.15; ///< with the active region: snow within this of the board's box stays awake (m)
    /// While the turn starts (t < active_region_start_s) the margin is
    /// active_region_start_margin_m: the snow that takes the board's load then
    /// lies further out: with 0.15 m from the start R10's peak lateral force
    /// comes out 2-3 % below full stepping's on both beds validated, with
    /// 0.30 m for 0.4 s within 0.2 %, at ~1.35x the time (docs/validation.md).
    double active_region_start_margin_m = 0.30; ///< the margin instead while t < active_region_start_s (m)
    double active_region_start_s = 0.4;   ///< how long the start margin holds (s); 0: none
    double active_region_wake_speed_m_s = 0.02; ///< with the active region: awake snow faster than this keeps itself and its neighbours awake (m/s)
    /// The particle pairs' contact law in float on differences taken in
    /// double (DemConfig::pair_precision kMixed); false: all in double. Its
    /// results differ from the double law's no more than a 1 nm shift of the
    /// board's start does (the bed is chaotic: docs/validation.md).
    bool mixed_precision = true;
    EdgeControl edge_control;             ///< the rider's edge-angle controller (off by default)
    RiderParams rider;                    ///< the rider's centre of mass at height (off by default)
    std::vector<TorqueSegment> torques = {
        {0.0, std::numeric_limits<double>::infinity(), Eigen::Vector3d(-30.0, 0.0, 0.0)},
        {0.0, 0.4, Eigen::Vector3d(0.0, 0.0, 5.0)},
    };
};

/// Differences inside these margins read `equivalent`: too small to matter
/// to a design, in each metric's own unit (docs/model.md, Comparisons).
struct ComparisonMargins {
    double final_lateral_m = 0.005;        ///< a quarter of a particle diameter (m)
    double max_lateral_m = 0.005;          ///< (m)
    double max_abs_force_Y_N = 1.0;        ///< about 2 % of the peak lateral force (N)
    double mean_attack_angle_deg = 0.2;    ///< (deg)
    double mean_edge_angle_deg = 0.2;      ///< (deg)
    double sink_m = 0.001;                 ///< (m)
    double turn_radius_m = 0.5;            ///< (m)
};

/// Board a against board b, by name.
struct BoardPair {
    std::string a, b;
};

/// How the study compares its boards. Each bed is a member: every board runs
/// on it, and a comparison pairs the two boards' values bed by bed.
struct CompareParams {
    /// The pairs compared; empty: each board against the one before it in
    /// the list (a = boards[i], b = boards[i - 1]).
    std::vector<BoardPair> pairs;
    ComparisonMargins margins;
    /// Members until resolved: beds are added bed_step at a time, up to
    /// max_bed_count, until the decide_on metrics of every pair are resolved
    /// or equivalent. Not above bed_count (or bed_count 1): bed_count beds, no more.
    int max_bed_count = 8;
    int bed_step = 2;  ///< beds added at each look
    /// The metrics (keys of study_metrics()) whose verdicts stop a study run
    /// until resolved: it adds beds while any of them is unresolved for any pair.
    /// Final Y alone by default: the peak lateral force of neighbouring
    /// sidecuts parts too weakly to resolve at any affordable member count.
    std::vector<std::string> decide_on = {"final_lateral_m"};
};

/// A board or run parameter swept over values: the study's boards are one
/// base board at each value (a run parameter's value in that board's run:
/// solver/run_sweep.h), and each metric's response to the value is fitted.
struct SweepParams {
    std::string field;           ///< a numeric board key ("sidecut_radius_m") or "run.<key>" ("run.initial_speed_m_s"); empty: no sweep
    std::vector<double> values;  ///< the field's value on each board, in board order
    bool fit_inverse = false;    ///< fit the metrics against 1 / value (final Y against 1/R)
};

/// A study: several boards, each run on the same K beds.
struct Study {
    std::string name = "study";
    SnowParams snow;
    BedParams bed;
    RunParams run;
    int bed_count = 4;                 ///< K beds built from seeds seed, seed+1, ... (the first look's members when comparing until resolved)
    CompareParams compare;
    SweepParams sweep;
    std::vector<BoardDesign> boards = {BoardDesign{}};
};

/// The paper's study as it ran: its four boards (straight, R15, R10, R5),
/// 1.2 s with every particle stepped, on one bed.
Study paper_study();

/// The study of one of its boards, as one run sees it: the shared settings
/// and that board, without what names the study's other boards (the
/// compared pairs, the sweep's one value a board); a run sweep's value of
/// that board (found by name) set in its run.
Study one_board_study(const Study& study, const BoardDesign& board);

/// Returns the first violated constraint as "field: message", or "" when valid.
/// The JSON codec reports every error with its path; this is the solver's own guard.
std::string check(const Study& study);

}  // namespace snowdem::solver
