#pragma once
// JSON views of store rows for the API.
#include "service/store/store.h"

#include <nlohmann/json.hpp>

namespace snowdem::service {

/// A run for GET /v1/runs/{id}; with_details adds the resolved scenario and the summary.
nlohmann::json run_view(Store& store, const RunRow& row, bool with_details);

/// A study for GET /v1/studies/{id}: its runs and the side-by-side table of the
/// succeeded ones. `table_text` receives the terminal table.
nlohmann::json study_view(Store& store, const StudyRow& study, std::string* table_text);

}  // namespace snowdem::service
