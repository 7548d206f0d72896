#include "service/api/metrics.h"

#include "service/common/clock.h"

#include <sstream>
#include <vector>

namespace snowdem::service {

void Metrics::count_request(const std::string& method, const std::string& route, int status, double seconds) {
    std::lock_guard lock(mutex_);
    Counter& c = requests_[{method, route, status}];
    ++c.count;
    c.seconds += seconds;
}

namespace {

// Label values escape \ " and newline.
std::string label(const std::string& v) {
    std::string out;
    for (char c : v) {
        if (c == '\\' || c == '"') out += '\\';
        if (c == '\n') { out += "\\n"; continue; }
        out += c;
    }
    return out;
}

void job_seconds_histogram(Store& store, std::ostringstream& o) {
    static const std::vector<double> kBounds_s = {1, 5, 15, 60, 300, 900, 3600};
    const JobSeconds h = store.job_seconds(kBounds_s);
    o << "# HELP snowdem_job_seconds Wall time of succeeded runs, from claim to results.\n"
         "# TYPE snowdem_job_seconds histogram\n";
    for (std::size_t i = 0; i < kBounds_s.size(); ++i)
        o << "snowdem_job_seconds_bucket{le=\"" << kBounds_s[i] << "\"} " << h.at_most[i] << "\n";
    o << "snowdem_job_seconds_bucket{le=\"+Inf\"} " << h.count << "\n";
    o << "snowdem_job_seconds_sum " << h.sum_s << "\n";
    o << "snowdem_job_seconds_count " << h.count << "\n";
}

}  // namespace

std::string Metrics::render(Store& store, const Workers& workers) const {
    std::ostringstream o;
    o.precision(10);
    const StatusCounts c = store.count_by_status();
    o << "# HELP snowdem_jobs Runs in the store by status.\n# TYPE snowdem_jobs gauge\n";
    o << "snowdem_jobs{status=\"queued\"} " << c.queued << "\n";
    o << "snowdem_jobs{status=\"running\"} " << c.running << "\n";
    o << "snowdem_jobs{status=\"succeeded\"} " << c.succeeded << "\n";
    o << "snowdem_jobs{status=\"failed\"} " << c.failed << "\n";
    o << "snowdem_jobs{status=\"cancelled\"} " << c.cancelled << "\n";
    o << "# HELP snowdem_queue_depth Runs waiting for a worker.\n# TYPE snowdem_queue_depth gauge\n";
    o << "snowdem_queue_depth " << c.queued << "\n";
    job_seconds_histogram(store, o);
    o << "# HELP snowdem_particle_steps_per_second Mean solver throughput of the last 10 succeeded runs.\n"
         "# TYPE snowdem_particle_steps_per_second gauge\n";
    o << "snowdem_particle_steps_per_second " << store.recent_particle_steps_per_s(10) << "\n";
    o << "# HELP snowdem_workers_seen Workers (threads and processes) seen in the last 10 s.\n"
         "# TYPE snowdem_workers_seen gauge\n";
    o << "snowdem_workers_seen " << store.workers_seen_since(unix_now_s() - 10.0) << "\n";
    o << "# HELP snowdem_workers_in_process Worker threads of this server, and those alive.\n"
         "# TYPE snowdem_workers_in_process gauge\n";
    o << "snowdem_workers_in_process{state=\"configured\"} " << workers.in_process << "\n";
    o << "snowdem_workers_in_process{state=\"alive\"} " << workers.in_process_alive << "\n";
    std::lock_guard lock(mutex_);
    o << "# HELP snowdem_http_requests_total HTTP requests answered.\n# TYPE snowdem_http_requests_total counter\n";
    for (const auto& [key, v] : requests_)
        o << "snowdem_http_requests_total{method=\"" << label(std::get<0>(key)) << "\",route=\""
          << label(std::get<1>(key)) << "\",status=\"" << std::get<2>(key) << "\"} " << v.count << "\n";
    o << "# HELP snowdem_http_request_seconds_total Time spent answering HTTP requests.\n"
         "# TYPE snowdem_http_request_seconds_total counter\n";
    for (const auto& [key, v] : requests_)
        o << "snowdem_http_request_seconds_total{method=\"" << label(std::get<0>(key)) << "\",route=\""
          << label(std::get<1>(key)) << "\",status=\"" << std::get<2>(key) << "\"} " << v.seconds << "\n";
    return o.str();
}

}  // namespace snowdem::service
