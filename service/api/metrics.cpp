#include "service/api/metrics.h"

#include "service/common/clock.h"

#include <sstream>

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
    static const double kBuckets[] = {1, 5, 15, 60, 300, 900, 3600};
    std::string sql = "SELECT count(*), coalesce(sum(d), 0)";
    for (double b : kBuckets) sql += ", coalesce(sum(d <= " + std::to_string(b) + "), 0)";
    sql += " FROM (SELECT finished_at - started_at AS d FROM runs WHERE status = 'succeeded' AND started_at IS NOT NULL)";
    auto st = store.db().prepare(sql);
    st.step();
    o << "# HELP snowdem_job_seconds Wall time of succeeded runs, from claim to results.\n"
         "# TYPE snowdem_job_seconds histogram\n";
    int i = 2;
    for (double b : kBuckets) o << "snowdem_job_seconds_bucket{le=\"" << b << "\"} " << st.int64(i++) << "\n";
    o << "snowdem_job_seconds_bucket{le=\"+Inf\"} " << st.int64(0) << "\n";
    o << "snowdem_job_seconds_sum " << st.real(1) << "\n";
    o << "snowdem_job_seconds_count " << st.int64(0) << "\n";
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
    {
        auto st = store.db().prepare(
            "SELECT coalesce(avg(particle_steps_per_s), 0), count(*) FROM (SELECT s.particle_steps_per_s FROM "
            "summaries s JOIN runs r ON r.id = s.run_id ORDER BY r.finished_at DESC LIMIT 10)");
        st.step();
        o << "# HELP snowdem_particle_steps_per_second Mean solver throughput of the last 10 succeeded runs.\n"
             "# TYPE snowdem_particle_steps_per_second gauge\n";
        o << "snowdem_particle_steps_per_second " << st.real(0) << "\n";
    }
    {
        auto st = store.db().prepare("SELECT count(*) FROM workers WHERE last_seen_at > ?1");
        st.bind(1, unix_now_s() - 10.0);
        st.step();
        o << "# HELP snowdem_workers_seen Workers (threads and processes) seen in the last 10 s.\n"
             "# TYPE snowdem_workers_seen gauge\n";
        o << "snowdem_workers_seen " << st.int64(0) << "\n";
    }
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
