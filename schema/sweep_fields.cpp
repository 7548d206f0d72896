#include "sweep_fields.h"

#include "solver/run_sweep.h"

#include <algorithm>

namespace snowdem::schema {

namespace {

bool numeric(const FieldRule& r) { return r.type == FieldType::number || r.type == FieldType::number_or_null; }

template <class T>
const Field<T>* find_field(std::span<const Field<T>> table, std::string_view key) {
    const auto it = std::find_if(table.begin(), table.end(), [&](const Field<T>& f) { return f.rule.key == key; });
    return it == table.end() ? nullptr : &*it;
}

// The run table's rule of a sweepable "run.<key>" or "run.edge_control.<key>".
const FieldRule* run_rule(std::string_view field) {
    if (!solver::find_run_sweep_field(field)) return nullptr;
    constexpr std::string_view run = "run.", edge = "run.edge_control.";
    if (field.starts_with(edge)) {
        const auto* f = find_field(edge_control_fields(), field.substr(edge.size()));
        return f ? &f->rule : nullptr;
    }
    const auto* f = find_field(run_fields(), field.substr(run.size()));
    return f ? &f->rule : nullptr;
}

}  // namespace

std::vector<std::string> sweep_field_keys() {
    std::vector<std::string> keys;
    for (const auto& f : board_fields())
        if (numeric(f.rule)) keys.emplace_back(f.rule.key);
    for (const auto& f : solver::run_sweep_fields()) keys.emplace_back(f.field);
    return keys;
}

const FieldRule* sweep_field_rule(std::string_view field) {
    if (const auto* f = swept_board_field(field)) return &f->rule;
    return run_rule(field);
}

const Field<solver::BoardDesign>* swept_board_field(std::string_view field) {
    const auto* f = find_field(board_fields(), field);
    return f && numeric(f->rule) ? f : nullptr;
}

}  // namespace snowdem::schema
