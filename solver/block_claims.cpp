#include "block_claims.h"

#include <iterator>

namespace snowdem::solver {

std::vector<BlockEnd> equal_block_ends(int blocks) {
    std::vector<BlockEnd> ends;
    for (int t = 1; t <= blocks; ++t) ends.push_back({t, blocks});
    return ends;
}

std::vector<BlockEnd> two_ended_block_ends() {
    // in 64ths: one half 16, 8, 4, 2, 1, 1 (five halvings, then the last
    // again), the other half its mirror image
    constexpr long kDen = 64;
    const long half[] = {16, 8, 4, 2, 1, 1};
    std::vector<BlockEnd> ends;
    long done = 0;
    for (long size : half) ends.push_back({done += size, kDen});
    for (auto it = std::rbegin(half); it != std::rend(half); ++it) ends.push_back({done += *it, kDen});
    return ends;  // the last ends at 64 / 64
}

std::vector<BlockEnd> thread_block_ends(int threads) {
    return threads == 2 ? two_ended_block_ends() : equal_block_ends(threads);
}

}  // namespace snowdem::solver
