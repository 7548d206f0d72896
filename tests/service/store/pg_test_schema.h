#pragma once
// A schema of its own in the PostgreSQL test server's database, dropped on
// destruction: tests running at once never see each other's rows.
#include <string>

namespace snowdem::test {

/// The test server's database: SNOWDEM_TEST_POSTGRESQL, or the first line of
/// the file SNOWDEM_TEST_POSTGRESQL_URL_FILE names (pg_test_server.sh writes
/// it); "" when there is none.
std::string postgres_test_url();
/// True where every backend must be tested (CI=true): no server is a failure, not a skip.
bool postgres_required();

class PgTestSchema {
public:
    /// Creates the schema in the database at `url`.
    explicit PgTestSchema(std::string url);
    ~PgTestSchema();
    PgTestSchema(const PgTestSchema&) = delete;
    PgTestSchema& operator=(const PgTestSchema&) = delete;

    /// A --db URL whose connections see only this schema.
    const std::string& spec() const { return spec_; }
    /// Rows of `table` matching `where`.
    long count(const std::string& table, const std::string& where = "TRUE") const;

private:
    std::string url_, name_, spec_;
};

}  // namespace snowdem::test
