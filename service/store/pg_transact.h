#pragma once
// PgStore::transact, for the pg_*.cpp files that define PgStore's queries.
#include "service/store/pg_store.h"

#include <type_traits>

namespace snowdem::service {

template <class F>
auto PgStore::transact(F&& body) {
    for (int attempt = 1;; ++attempt) {
        try {
            pqxx::work tx(connection());
            if constexpr (std::is_void_v<decltype(body(tx))>) {
                body(tx);
                tx.commit();
                return;
            } else {
                auto out = body(tx);
                tx.commit();
                return out;
            }
        } catch (const pqxx::broken_connection& e) {
            drop_connection();
            // A connection the server dropped (it restarted) fails before or
            // inside the transaction, never after its commit (that is
            // pqxx::in_doubt_error): the server rolled it back, so running it
            // once more on a new connection is safe.
            if (attempt == 1) continue;
            throw StoreUnavailable(std::string("PostgreSQL connection lost: ") + e.what());
        }
    }
}

}  // namespace snowdem::service
