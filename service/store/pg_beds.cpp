// Settled beds on PostgreSQL: the checkpoint in `beds` by key, built once
// store-wide under a session advisory lock on the key, the builder's sign of
// life in `bed_builds` (times on the server's clock: hosts' clocks differ).
#include "service/store/pg_transact.h"

namespace snowdem::service {
namespace {

/// First key of the two-key advisory locks of bed builds (a space apart from
/// the one-key locks of migrations and idempotency keys).
constexpr int kBedLockClass = 0x626564;  // "bed"

}  // namespace

std::optional<std::string> PgStore::read_bed(const std::string& key) {
    return transact([&](pqxx::work& tx) -> std::optional<std::string> {
        const auto r = tx.exec_params("SELECT checkpoint FROM beds WHERE bed_key = $1", key);
        if (r.empty()) return std::nullopt;
        return pqxx::binarystring(r[0][0]).str();
    });
}

void PgStore::write_bed(const std::string& key, const std::string& checkpoint, const std::string& builder) {
    transact([&](pqxx::work& tx) {
        tx.exec_params("INSERT INTO beds (bed_key, checkpoint, size_bytes, built_by, built_at) "
                       "VALUES ($1, $2, $3, $4, extract(epoch FROM clock_timestamp())) ON CONFLICT (bed_key) DO NOTHING",
                       key, pqxx::binarystring(checkpoint.data(), checkpoint.size()),
                       static_cast<long long>(checkpoint.size()), builder);
    });
}

bool PgStore::try_lock_bed(const std::string& key) {
    return transact([&](pqxx::work& tx) {
        return tx.exec_params("SELECT pg_try_advisory_lock($1, hashtext($2))", kBedLockClass, key)[0][0].as<bool>();
    });
}

void PgStore::unlock_bed(const std::string& key) {
    transact([&](pqxx::work& tx) {
        tx.exec_params("DELETE FROM bed_builds WHERE bed_key = $1", key);
        tx.exec_params("SELECT pg_advisory_unlock($1, hashtext($2))", kBedLockClass, key);
    });
}

void PgStore::touch_bed_build(const std::string& key, const std::string& builder) {
    transact([&](pqxx::work& tx) {
        tx.exec_params("INSERT INTO bed_builds (bed_key, builder, touched_at) "
                       "VALUES ($1, $2, extract(epoch FROM clock_timestamp())) ON CONFLICT (bed_key) DO UPDATE "
                       "SET builder = excluded.builder, touched_at = excluded.touched_at",
                       key, builder);
    });
}

std::optional<double> PgStore::bed_builder_silent_s(const std::string& key) {
    return transact([&](pqxx::work& tx) -> std::optional<double> {
        const auto r = tx.exec_params(
            "SELECT extract(epoch FROM clock_timestamp()) - touched_at FROM bed_builds WHERE bed_key = $1", key);
        if (r.empty()) return std::nullopt;
        return r[0][0].as<double>();
    });
}

}  // namespace snowdem::service
