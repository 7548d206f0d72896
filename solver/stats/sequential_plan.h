#pragma once
// Members added until every comparison is resolved: the looks a study may
// take and the interval level each look uses so that stopping at the first
// resolved look keeps the error rates of a fixed 95 % design.
#include <vector>

namespace snowdem::stats {

/// Looks at min_members, min_members + step, ..., max_members (the last look
/// is max_members even when the steps do not land on it).
struct SequentialPlan {
    int min_members = 4;  ///< members of the first look (>= 2)
    int max_members = 4;  ///< members of the last look (>= min_members)
    int step = 1;         ///< members added between looks (>= 1)

    bool sequential() const { return max_members > min_members; }
};

/// The member counts of each look, ascending.
std::vector<int> look_members(const SequentialPlan& plan);

/// Two-sided level of each look's interval: 1 - (1 - level) / looks
/// (Bonferroni over the looks). A difference of zero then reads greater or
/// less at some look with probability at most 1 - level, however the study
/// stops; each look's interval covers the true difference with at least
/// `level` jointly over all looks.
double per_look_level(const SequentialPlan& plan, double level = 0.95);

}  // namespace snowdem::stats
