#pragma once
// The components of the OpenAPI document: response bodies and request bodies.
#include <nlohmann/json.hpp>

namespace snowdem::service {

/// {"schemas": {...}, "securitySchemes": {...}}; the study body is the scenario schema.
nlohmann::json openapi_components();

}  // namespace snowdem::service
