#pragma once
// The OpenAPI 3.1 description of every route (routes.h lists the same).
#include <nlohmann/json.hpp>

namespace snowdem::service {

/// With `auth` the write operations declare the bearer security scheme.
nlohmann::json openapi_document(bool auth);

}  // namespace snowdem::service
