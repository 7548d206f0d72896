#pragma once
// How the threads of a pass share its blocks of rows (DESIGN.md §4). A block
// writes only its own particles (and its list of forces on later blocks'
// particles, added after the barrier in block order), so which thread runs it
// changes no bit: the split alone fixes the summation order.
//
// With two threads the blocks are handed out from the two ends of the rows:
// the first thread takes them from the front, the second from the back, until
// they meet. Each thread works on a contiguous run of rows, pass after pass
// (the particles stay in its caches), and a thread on a slower core (a busy
// neighbour on a shared host) simply takes fewer blocks. With one block a
// thread, as before, the slower thread set the pace: on the 100 k bench the
// first thread waited at the barrier for 8-9 % of the samples (perf).
#include <omp.h>

#include <vector>

namespace snowdem::solver {

/// Where each of `blocks` equal blocks ends, as shares of the work (ascending,
/// the last 1).
std::vector<double> equal_block_ends(int blocks);

/// Where the blocks for two threads taking them from the two ends end:
/// halving from either end towards the middle (25 %, 12.5 %, 6.25 %, 3.1 %,
/// 1.6 %, 1.6 % | 1.6 %, 1.6 %, 3.1 %, ... 25 %), so the last blocks taken,
/// where the threads meet, are small.
std::vector<double> two_ended_block_ends();

/// The blocks of one pass not yet taken.
class BlockClaims {
public:
    explicit BlockClaims(int blocks) : blocks_(blocks), back_(blocks - 1) {}
    int blocks() const { return blocks_; }
    /// The next block from the front or from the back, or -1 when none is left.
    int next(bool from_front) {
        int t;
#pragma omp critical(snowdem_block_claims)
        t = front_ > back_ ? -1 : from_front ? front_++ : back_--;
        return t;
    }

private:
    int blocks_, front_ = 0, back_;
};

/// Inside a parallel region: visit(t) for the blocks this thread takes. Two
/// threads take them from the two ends; any other count in turn (block t to
/// thread t mod threads), as one block a thread always was.
template <class Visit>
void for_claimed_blocks(BlockClaims& claims, Visit&& visit) {
    const int thread = omp_get_thread_num(), threads = omp_get_num_threads();
    if (threads == 2) {
        for (int t; (t = claims.next(thread == 0)) >= 0;) visit(t);
        return;
    }
    for (int t = thread; t < claims.blocks(); t += threads) visit(t);
}

}  // namespace snowdem::solver
