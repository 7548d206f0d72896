#pragma once
// How the threads of a pass share its blocks of rows. A block
// writes only its own particles (and its list of forces on later blocks'
// particles, added after the barrier in block order), so which thread runs it
// changes no bit: the split alone fixes the summation order.
//
// With two threads the blocks are handed out from the two ends of the rows:
// the first thread takes them from the front, the second from the back, until
// they meet. Each thread keeps to its end of the rows, pass after pass (the
// particles stay in its caches), and a thread on a slower core (a busy
// neighbour on a shared host) simply takes fewer blocks. With one fixed block
// a thread the slower thread would set the pace: on the 100 k bench the first
// thread then waits at the barrier for 8-9 % of the samples (perf).
#include <omp.h>

#include <atomic>
#include <cstdint>
#include <vector>

namespace snowdem::solver {

/// Where a block ends: the share num / den of the work before its end. A
/// fraction, so that a split computes total * num / den, which gives equal
/// blocks the same bounds to the bit as a division of the rows.
struct BlockEnd {
    long num = 1, den = 1;
};

/// Where each of `blocks` equal blocks ends (ascending, the last 1).
std::vector<BlockEnd> equal_block_ends(int blocks);

/// Where the blocks for two threads taking them from the two ends end:
/// halving from either end towards the middle (25 %, 12.5 %, 6.25 %, 3.1 %,
/// 1.6 %, 1.6 % | 1.6 %, 1.6 %, 3.1 %, ... 25 %), so the last blocks taken,
/// where the threads meet, are small.
std::vector<BlockEnd> two_ended_block_ends();

/// The blocks of a split made for `threads` threads, to match how
/// for_claimed_blocks() hands them out: two_ended_block_ends() for two,
/// otherwise one block a thread.
std::vector<BlockEnd> thread_block_ends(int threads);

/// The blocks of one pass not yet taken: [front, end) in one atomic word
/// (front in its low half), so taking one is a compare-and-swap, with no
/// lock shared between passes or runs. The claims order nothing but
/// themselves: what a block reads was written before the pass's barrier.
class BlockClaims {
public:
    explicit BlockClaims(int blocks) : blocks_(blocks), state_(std::uint64_t(std::uint32_t(blocks)) << 32) {}
    int blocks() const { return blocks_; }
    /// The next block from the front or from the back, or -1 when none is left.
    int next(bool from_front) {
        std::uint64_t now = state_.load(std::memory_order_relaxed);
        for (;;) {
            const std::uint32_t front = std::uint32_t(now), end = std::uint32_t(now >> 32);
            if (front >= end) return -1;
            const std::uint64_t after = from_front ? (std::uint64_t(end) << 32) | (front + 1)
                                                   : (std::uint64_t(end - 1) << 32) | front;
            if (state_.compare_exchange_weak(now, after, std::memory_order_relaxed))
                return static_cast<int>(from_front ? front : end - 1);
        }
    }

private:
    int blocks_;
    std::atomic<std::uint64_t> state_;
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
