#pragma once
// The keys a study's sweep may name and the rule its values follow: a
// numeric board key (bare, as in a board) or a run parameter of
// solver/run_sweep.h ("run.initial_speed_m_s"), whose rule is that key's in
// the run's table.
#include "field_rules.h"

#include <string>
#include <string_view>
#include <vector>

namespace snowdem::schema {

/// The numeric board keys, then the run parameters, in table order.
std::vector<std::string> sweep_field_keys();

/// The range and type of a sweep's values of `field`; nullptr for a key no sweep may name.
const FieldRule* sweep_field_rule(std::string_view field);

/// The board table's entry of a swept board key; nullptr for a run parameter.
const Field<solver::BoardDesign>* swept_board_field(std::string_view field);

}  // namespace snowdem::schema
