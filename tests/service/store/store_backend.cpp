#include "store_backend.h"

#include "service/store/open_store.h"

#include <cstdlib>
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

void StoreBackend::SetUp() {
    if (GetParam() == "sqlite") {
        spec_ = dir_.file("store.db");
    } else if (GetParam() == "postgresql") {
        const std::string url = postgres_test_url();
        if (url.empty()) {
            if (postgres_required()) FAIL() << "no PostgreSQL test server in CI: every backend must be tested";
            GTEST_SKIP() << "no PostgreSQL test server (ctest's store_tests_postgresql starts one)";
        }
        pg_ = std::make_unique<PgTestSchema>(url);
        spec_ = pg_->spec();
    } else {
        FAIL() << "unknown backend " << GetParam();
    }
    store_ = service::open_store(spec_);
}

void StoreBackend::TearDown() {
    store_.reset();
    pg_.reset();
}

std::unique_ptr<service::Store> StoreBackend::open() const { return service::open_store(spec_, 5000, false); }

long StoreBackend::count(const std::string& table, const std::string& where) const {
    return pg_ ? pg_->count(table, where) : count_rows(spec_, table, where);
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
