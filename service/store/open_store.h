#pragma once
// The backend a --db value names: a postgresql:// (or postgres://) URL opens
// the PostgreSQL store, anything else is the path of a SQLite file.
#include "service/store/store.h"

#include <memory>
#include <string>

namespace snowdem::service {

/// True for "postgresql://..." and "postgres://..." (libpq's URI forms).
bool is_postgres_url(const std::string& spec);

/// One connection to the store at `spec`, migrated first when `migrate_schema`.
/// `busy_timeout_ms` bounds a SQLite lock wait.
std::unique_ptr<Store> open_store(const std::string& spec, int busy_timeout_ms = 5000, bool migrate_schema = true);

/// `spec` fit for a log line: a URL's password is replaced by "***".
std::string printable_store_spec(const std::string& spec);

}  // namespace snowdem::service
