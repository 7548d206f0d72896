#include "block_claims.h"

namespace snowdem::solver {

std::vector<double> equal_block_ends(int blocks) {
    std::vector<double> ends;
    for (int t = 1; t <= blocks; ++t) ends.push_back(double(t) / blocks);
    return ends;
}

std::vector<double> two_ended_block_ends() {
    // one half: 25 %, 12.5 %, ... five halvings, then the last again
    constexpr int kHalvings = 5;
    std::vector<double> half;
    double left = 0.5;
    for (int k = 0; k < kHalvings; ++k) half.push_back(left /= 2);
    half.push_back(left);
    std::vector<double> ends;
    double done = 0;
    for (double size : half) ends.push_back(done += size);
    for (auto it = half.rbegin(); it != half.rend(); ++it) ends.push_back(done += *it);
    ends.back() = 1.0;
    return ends;
}

}  // namespace snowdem::solver
