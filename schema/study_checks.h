#pragma once
// The cross-field rules of a decoded study: solver::check on each board and on
// the shared settings, its messages turned into JSON pointers of the document.
#include "error_list.h"
#include "study_layout.h"

#include "solver/scenario.h"

namespace snowdem::schema {

/// Adds to `errors` what solver::check finds, per board (so every board's
/// problem is reported, not only the first) and for the shared settings.
void check_study(const solver::Study& s, const StudyLayout& at, ErrorList& errors);

}  // namespace snowdem::schema
