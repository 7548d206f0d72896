#pragma once
// A property along the board's length in JSON (a board's flex profiles):
// null for "derived from the design", or {"x_m": [...], "value": [...]}.
#include "error_list.h"
#include "field_rules.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace snowdem::schema {

/// The profile at `ptr`: null gives an empty table (derived); an object gives
/// its stations, each x_m within kProfileReach_m and each value within
/// `values`' range, kMinProfileStations to kMaxProfileStations of them, as
/// many of each. Errors go to `errors` at their pointers, and give nothing.
/// (Whether x_m ascends is solver::check's, which names the profile.)
std::optional<solver::flex::ProfileTable> decode_profile(const nlohmann::json& doc, const std::string& ptr,
                                                         const FieldRule& values, ErrorList& errors);

/// null for an empty table, else {"x_m": [...], "value": [...]}.
nlohmann::json encode_profile(const solver::flex::ProfileTable& table);

}  // namespace snowdem::schema
