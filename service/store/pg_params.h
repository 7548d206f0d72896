#pragma once
// Parameters of one PostgreSQL statement ($1, $2, ...) built at run time, as
// text: NULL for an absent value and for NaN or infinity (as SQLite stores
// them), doubles to 17 significant digits so they read back bit for bit.
#include <pqxx/pqxx>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace snowdem::service {

class PgParams {
public:
    PgParams& add(std::int64_t v);
    PgParams& add(int v) { return add(static_cast<std::int64_t>(v)); }
    /// NaN and infinities become NULL.
    PgParams& add(double v);
    PgParams& add(bool v);
    PgParams& add(const std::string& v);
    PgParams& add(const char* v) { return add(std::string(v)); }
    PgParams& add_null();
    template <class T>
    PgParams& add(const std::optional<T>& v) { return v ? add(*v) : add_null(); }

    /// Runs `sql` with these parameters in `tx`.
    pqxx::result exec(pqxx::transaction_base& tx, const std::string& sql) const;

private:
    std::vector<std::optional<std::string>> values_;
};

/// A double as text that reads back to the same bits (NaN and infinities: NULL).
std::optional<std::string> pg_real_text(double v);

/// Column `col` of `row` read as double, `if_null` when NULL.
double pg_real_or(const pqxx::row& row, int col, double if_null);
std::optional<double> pg_real_opt(const pqxx::row& row, int col);
std::optional<std::string> pg_text_opt(const pqxx::row& row, int col);

}  // namespace snowdem::service
