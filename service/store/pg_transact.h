#pragma once
// PgStore::transact, for the pg_*.cpp files that define PgStore's queries.
#include "service/store/pg_store.h"

#include <type_traits>

namespace snowdem::service {

template <class F>
auto PgStore::transact(F&& body) {
    try {
        pqxx::work tx(connection());
        if constexpr (std::is_void_v<decltype(body(tx))>) {
            body(tx);
            tx.commit();
        } else {
            auto out = body(tx);
            tx.commit();
            return out;
        }
    } catch (const pqxx::broken_connection& e) {
        drop_connection();
        throw StoreUnavailable(std::string("PostgreSQL connection lost: ") + e.what());
    }
}

}  // namespace snowdem::service
