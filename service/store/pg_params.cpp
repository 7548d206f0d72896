#include "service/store/pg_params.h"

#include <cmath>
#include <cstdio>

namespace snowdem::service {

std::optional<std::string> pg_real_text(double v) {
    if (!std::isfinite(v)) return std::nullopt;
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v);
    return std::string(text);
}

PgParams& PgParams::add(std::int64_t v) {
    values_.emplace_back(std::to_string(v));
    return *this;
}

PgParams& PgParams::add(double v) {
    values_.push_back(pg_real_text(v));
    return *this;
}

PgParams& PgParams::add(bool v) {
    values_.emplace_back(v ? "true" : "false");
    return *this;
}

PgParams& PgParams::add(const std::string& v) {
    values_.emplace_back(v);
    return *this;
}

PgParams& PgParams::add_null() {
    values_.emplace_back(std::nullopt);
    return *this;
}

pqxx::result PgParams::exec(pqxx::transaction_base& tx, const std::string& sql) const {
    // a null pointer is a NULL parameter (string_traits<const char*>::is_null)
    std::vector<const char*> texts;
    texts.reserve(values_.size());
    for (const auto& v : values_) texts.push_back(v ? v->c_str() : nullptr);
    return tx.exec_params(sql, pqxx::prepare::make_dynamic_params(texts));
}

double pg_real_or(const pqxx::row& row, int col, double if_null) {
    return row[col].is_null() ? if_null : row[col].as<double>();
}

std::optional<double> pg_real_opt(const pqxx::row& row, int col) {
    if (row[col].is_null()) return std::nullopt;
    return row[col].as<double>();
}

std::optional<std::string> pg_text_opt(const pqxx::row& row, int col) {
    if (row[col].is_null()) return std::nullopt;
    return row[col].as<std::string>();
}

}  // namespace snowdem::service
