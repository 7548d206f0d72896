#include "service/store/open_store.h"

#include "service/store/pg_store.h"
#include "service/store/sqlite_store.h"

namespace snowdem::service {

bool is_postgres_url(const std::string& spec) {
    return spec.rfind("postgresql://", 0) == 0 || spec.rfind("postgres://", 0) == 0;
}

std::unique_ptr<Store> open_store(const std::string& spec, int busy_timeout_ms, bool migrate_schema) {
    if (is_postgres_url(spec)) return std::make_unique<PgStore>(spec, migrate_schema);
    return std::make_unique<SqliteStore>(spec, busy_timeout_ms, migrate_schema);
}

std::string printable_store_spec(const std::string& spec) {
    if (!is_postgres_url(spec)) return spec;
    // postgresql://user:password@host/db: the password is between the first ':' after the scheme and '@'
    const auto scheme_end = spec.find("://") + 3;
    const auto at = spec.find('@', scheme_end);
    if (at == std::string::npos) return spec;
    const auto colon = spec.find(':', scheme_end);
    if (colon == std::string::npos || colon > at) return spec;
    return spec.substr(0, colon + 1) + "***" + spec.substr(at);
}

}  // namespace snowdem::service
