#pragma once
#include <stdexcept>
#include <string>

namespace snowdem::solver {

/// The run diverged (NaN, or a speed above the bound). what() names the step,
/// the time and the particle (or the board).
struct NumericalFailure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The observer asked to stop.
struct Cancelled : std::runtime_error {
    Cancelled() : std::runtime_error("cancelled") {}
};

/// A scenario the solver refuses (e.g. dt above t_c / 10).
struct InvalidScenario : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

}  // namespace snowdem::solver
