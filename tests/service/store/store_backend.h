#pragma once
// A store test run once per backend: TEST_P(StoreBackend, ...) gets a fresh,
// empty, migrated store of the backend its parameter names ("sqlite": a file
// in a temp dir; "postgresql": a schema of its own in the test server's
// database, see store_backend.cpp). The backends instantiated are those of
// SNOWDEM_TEST_BACKENDS (default "sqlite").
#include "service/store/store.h"
#include "../test_support.h"
#include "pg_test_schema.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace snowdem::test {

/// "sqlite" and/or "postgresql", from SNOWDEM_TEST_BACKENDS (comma-separated).
std::vector<std::string> test_backends();

class StoreBackend : public ::testing::TestWithParam<std::string> {
protected:
    void SetUp() override;
    void TearDown() override;

    /// The --db value of this test's store.
    const std::string& spec() const { return spec_; }
    /// A new connection (migrated by SetUp already).
    std::unique_ptr<service::Store> open() const;
    /// The connection SetUp opened.
    service::Store& store() { return *store_; }
    /// Rows of `table` matching `where` (SQL both engines read the same way).
    long count(const std::string& table, const std::string& where = "TRUE") const;

private:
    TempDir dir_;
    std::string spec_;
    std::unique_ptr<PgTestSchema> pg_;  ///< postgresql: this test's schema
    std::unique_ptr<service::Store> store_;
};

/// Queues `runs` single runs (max_attempts 2) through `store`.
void enqueue_runs(service::Store& store, int runs);

}  // namespace snowdem::test
