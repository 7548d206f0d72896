#include "particles.h"

#include <algorithm>
#include <cassert>

namespace snowdem::solver {

void Particles::resize(std::size_t n) {
    position_m.resize(3 * n);
    velocity_m_s.resize(3 * n);
    angular_velocity_rad_s.resize(3 * n);
    force_N.resize(3 * n);
    torque_Nm.resize(3 * n);
    radius_m.resize(n);
    mass_kg.resize(n);
    settled_position_m.resize(3 * n);
    flag.resize(n);
    id.resize(n);
}

void Particles::add(double x, double y, double z, double radius, double mass, ParticleFlag f) {
    const std::size_t k = size();
    resize(k + 1);
    position_m[3 * k] = x, position_m[3 * k + 1] = y, position_m[3 * k + 2] = z;
    settled_position_m[3 * k] = static_cast<float>(x);
    settled_position_m[3 * k + 1] = static_cast<float>(y);
    settled_position_m[3 * k + 2] = static_cast<float>(z);
    for (int d = 0; d < 3; ++d) {
        velocity_m_s[3 * k + d] = angular_velocity_rad_s[3 * k + d] = 0;
        force_N[3 * k + d] = torque_Nm[3 * k + d] = 0;
    }
    radius_m[k] = radius;
    mass_kg[k] = mass;
    flag[k] = f;
    id[k] = static_cast<std::uint32_t>(k);
}

std::size_t Particles::count(ParticleFlag f) const {
    return static_cast<std::size_t>(std::count(flag.begin(), flag.end(), static_cast<std::uint8_t>(f)));
}

double Particles::largest_radius_m() const {
    double r = 0;
    for (std::size_t i = 0; i < size(); ++i)
        if (flag[i] != kLost) r = std::max(r, radius_m[i]);
    return r;
}

namespace {

template <class T>
void permute_array(std::vector<T>& a, const std::vector<std::uint32_t>& order, int stride) {
    std::vector<T> out(order.size() * stride);
    for (std::size_t k = 0; k < order.size(); ++k)
        for (int d = 0; d < stride; ++d) out[stride * k + d] = a[stride * order[k] + d];
    a.swap(out);
}

}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
    assert(order.size() <= size());
    permute_array(position_m, order, 3);
    permute_array(velocity_m_s, order, 3);
    permute_array(angular_velocity_rad_s, order, 3);
    permute_array(force_N, order, 3);
    permute_array(torque_Nm, order, 3);
    permute_array(radius_m, order, 1);
    permute_array(mass_kg, order, 1);
    permute_array(settled_position_m, order, 3);
    permute_array(flag, order, 1);
    permute_array(id, order, 1);
}

}  // namespace snowdem::solver
