#include "pg_test_schema.h"

#include <pqxx/pqxx>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>

namespace snowdem::test {

std::string postgres_test_url() {
    if (const char* url = std::getenv("SNOWDEM_TEST_POSTGRESQL"); url && *url) return url;
    const char* file = std::getenv("SNOWDEM_TEST_POSTGRESQL_URL_FILE");
    if (!file || !*file) return "";
    std::ifstream in(file);
    std::string url;
    std::getline(in, url);
    return url;
}

bool postgres_required() {
    const char* ci = std::getenv("CI");
    return ci && std::string(ci) == "true";
}

PgTestSchema::PgTestSchema(std::string url) : url_(std::move(url)) {
    static std::atomic<int> serial{0};
    name_ = "t_" + std::to_string(::getpid()) + "_" + std::to_string(serial++);
    pqxx::connection admin(url_);
    pqxx::work tx(admin);
    tx.exec("DROP SCHEMA IF EXISTS " + name_ + " CASCADE");
    tx.exec("CREATE SCHEMA " + name_);
    tx.commit();
    spec_ = url_ + (url_.find('?') == std::string::npos ? "?" : "&") + "options=-csearch_path%3D" + name_;
}

PgTestSchema::~PgTestSchema() {
    try {
        pqxx::connection admin(url_);
        pqxx::work tx(admin);
        tx.exec("DROP SCHEMA IF EXISTS " + name_ + " CASCADE");
        tx.commit();
    } catch (...) {
        // the server is gone: its directory goes with it
    }
}

long PgTestSchema::count(const std::string& table, const std::string& where) const {
    pqxx::connection c(spec_);
    pqxx::work tx(c);
    return tx.exec("SELECT count(*) FROM " + table + " WHERE " + where)[0][0].as<long>();
}

}  // namespace snowdem::test
