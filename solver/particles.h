#pragma once
// Snow particles as flat arrays indexed by integer (structure of arrays).
// Hot data (stepped every step) first; cold data (set once) after.
#include <cstdint>
#include <vector>

namespace snowdem::solver {

/// Particle flags.
enum ParticleFlag : std::uint8_t {
    kMobile = 0,  ///< integrated
    kFixed = 1,   ///< part of the rough base: never moves
    kLost = 2,    ///< left the domain: no longer integrated nor in contact
};

/// All spheres of a bed, in the slope frame (x down the fall line, y across,
/// z normal to the slope). Arrays are (n) or (n x 3) interleaved xyz.
struct Particles {
    // hot
    std::vector<double> position_m;        ///< (n x 3) (m)
    std::vector<double> velocity_m_s;      ///< (n x 3) (m/s)
    std::vector<double> angular_velocity_rad_s;  ///< (n x 3) (rad/s)
    std::vector<double> force_N;           ///< (n x 3) (N)
    std::vector<double> torque_Nm;         ///< (n x 3) (N m)
    // cold
    std::vector<double> radius_m;          ///< (n) (m)
    std::vector<double> mass_kg;           ///< (n) (kg)
    /// (n x 3) position in the settled bed (m), for renders and VTK only: in
    /// float (~0.5 um at 10 m from the origin), 12 B a particle saved
    std::vector<float> settled_position_m;
    std::vector<std::uint8_t> flag;        ///< (n) ParticleFlag
    std::vector<std::uint32_t> id;         ///< (n) stable identity across re-sorting

    std::size_t size() const { return radius_m.size(); }
    void resize(std::size_t n);
    /// Appends one particle at rest.
    void add(double x, double y, double z, double radius, double mass, ParticleFlag f);
    std::size_t count(ParticleFlag f) const;
    /// Largest radius of the particles not lost (m); 0 for none.
    double largest_radius_m() const;
    /// Reorders every array by `order` (new index k takes old index order[k]);
    /// indices left out of `order` are dropped.
    void permute(const std::vector<std::uint32_t>& order);
};

}  // namespace snowdem::solver
