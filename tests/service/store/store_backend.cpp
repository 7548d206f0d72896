#include "store_backend.h"

#include "service/store/open_store.h"

#include <pqxx/pqxx>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace snowdem::test {

std::vector<std::string> test_backends() {
    const char* env = std::getenv("SNOWDEM_TEST_BACKENDS");
    std::vector<std::string> out;
    std::stringstream in(env && *env ? env : "sqlite");
    for (std::string name; std::getline(in, name, ',');)
        if (!name.empty()) out.push_back(name);
    return out;
}

namespace {

/// The test server's database: SNOWDEM_TEST_POSTGRESQL, or the first line of
/// the file SNOWDEM_TEST_POSTGRESQL_URL_FILE names (pg_test_server.sh writes it); "" when none.
std::string postgres_url() {
    if (const char* url = std::getenv("SNOWDEM_TEST_POSTGRESQL"); url && *url) return url;
    const char* file = std::getenv("SNOWDEM_TEST_POSTGRESQL_URL_FILE");
    if (!file || !*file) return "";
    std::ifstream in(file);
    std::string url;
    std::getline(in, url);
    return url;
}

}  // namespace

void StoreBackend::SetUp() {
    if (GetParam() == "sqlite") {
        spec_ = dir_.file("store.db");
    } else if (GetParam() == "postgresql") {
        const std::string url = postgres_url();
        if (url.empty()) {
            const char* ci = std::getenv("CI");
            if (ci && std::string(ci) == "true") FAIL() << "no PostgreSQL test server in CI: every backend must be tested";
            GTEST_SKIP() << "no PostgreSQL test server (ctest's store_tests_postgresql starts one)";
        }
        // a schema of this test's own: tests running at once never see each other's rows
        static std::atomic<int> serial{0};
        schema_ = "t_" + std::to_string(::getpid()) + "_" + std::to_string(serial++);
        {
            pqxx::connection admin(url);
            pqxx::work tx(admin);
            tx.exec("DROP SCHEMA IF EXISTS " + schema_ + " CASCADE");
            tx.exec("CREATE SCHEMA " + schema_);
            tx.commit();
        }
        spec_ = url + (url.find('?') == std::string::npos ? "?" : "&") + "options=-csearch_path%3D" + schema_;
    } else {
        FAIL() << "unknown backend " << GetParam();
    }
    store_ = service::open_store(spec_);
}

void StoreBackend::TearDown() {
    store_.reset();
    if (schema_.empty()) return;
    pqxx::connection admin(postgres_url());
    pqxx::work tx(admin);
    tx.exec("DROP SCHEMA IF EXISTS " + schema_ + " CASCADE");
    tx.commit();
}

std::unique_ptr<service::Store> StoreBackend::open() const { return service::open_store(spec_, 5000, false); }

long StoreBackend::count(const std::string& table, const std::string& where) const {
    if (schema_.empty()) return count_rows(spec_, table, where);
    pqxx::connection c(spec_);
    pqxx::work tx(c);
    return tx.exec("SELECT count(*) FROM " + table + " WHERE " + where)[0][0].as<long>();
}

void enqueue_runs(service::Store& store, int runs) {
    service::Submission s;
    s.route = "POST /v1/runs";
    s.request_json = "{}";
    s.max_attempts = 2;
    for (int i = 0; i < runs; ++i) s.runs.push_back({0, 0, "b", "key", "{}", "{}"});
    s.respond = [](std::int64_t, const std::vector<std::int64_t>&) { return service::StoredResponse{}; };
    store.submit(s);
}

}  // namespace snowdem::test
