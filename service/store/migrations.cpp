#include "service/store/migrations.h"

#include <stdexcept>

namespace snowdem::service {

int schema_version(Db& db) {
    auto st = db.prepare("PRAGMA user_version");
    return st.step() ? static_cast<int>(st.int64(0)) : 0;
}

int migrate(Db& db, const std::vector<Migration>& migrations) {
    // BEGIN IMMEDIATE serialises two processes migrating the same file at start.
    Transaction tx(db);
    int version = schema_version(db);
    const int newest = migrations.empty() ? 0 : migrations.back().version;
    if (version > newest)
        throw std::runtime_error("database '" + db.path() + "' has schema version " + std::to_string(version) +
                                 ", newer than this snowdem knows (" + std::to_string(newest) + ")");
    for (const Migration& m : migrations) {
        if (m.version <= version) continue;
        try {
            db.exec(m.sql);
        } catch (const SqliteError& e) {
            throw SqliteError(e.code, "migration " + m.name + ": " + e.what());
        }
        db.exec("PRAGMA user_version = " + std::to_string(m.version));
        version = m.version;
    }
    tx.commit();
    return version;
}

}  // namespace snowdem::service
