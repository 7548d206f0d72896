#include "sequential_plan.h"

#include <stdexcept>

namespace snowdem::stats {

std::vector<int> look_members(const SequentialPlan& p) {
    if (p.min_members < 2 || p.max_members < p.min_members || p.step < 1)
        throw std::invalid_argument("sequential plan: need 2 <= min_members <= max_members and step >= 1");
    std::vector<int> looks;
    for (int n = p.min_members; n < p.max_members; n += p.step) looks.push_back(n);
    looks.push_back(p.max_members);
    return looks;
}

double per_look_level(const SequentialPlan& plan, double level) {
    return 1 - (1 - level) / static_cast<double>(look_members(plan).size());
}

}  // namespace snowdem::stats
