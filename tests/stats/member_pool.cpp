#include "member_pool.h"

#include <fstream>
#include <sstream>

namespace snowdem::stats::testing {

std::vector<double> member_pool(const std::string& board, const std::string& metric) {
    std::ifstream in(std::string(SNOWDEM_STATS_DATA) + "/study_bed_members.csv");
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream row(line);
        std::string b, m, values;
        std::getline(row, b, ',');
        std::getline(row, m, ',');
        std::getline(row, values);
        if (b != board || m != metric) continue;
        std::istringstream v(values);
        std::vector<double> out;
        for (double x; v >> x;) out.push_back(x);
        return out;
    }
    return {};
}

}  // namespace snowdem::stats::testing
