#pragma once
// A property tabulated along the board's length: values at stations x (m),
// linear between them, held constant beyond the first and last station.
#include <string>
#include <vector>

namespace snowdem::solver::flex {

/// One property along the length: value[k] at x_m[k]; the unit is the field's.
struct ProfileTable {
    std::vector<double> x_m;    ///< stations along the length, ascending, body frame (m)
    std::vector<double> value;  ///< the property at each station (the field's unit)

    /// Linear interpolation; the end values beyond the ends.
    double at(double x_m) const;
};

/// A table holding one value everywhere.
ProfileTable uniform_profile(double value);

/// "" when the table is usable (same sizes, at least one station, ascending,
/// finite), else what is wrong.
std::string check(const ProfileTable& table);

}  // namespace snowdem::solver::flex
