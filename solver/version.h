#pragma once
namespace snowdem {
/// Version of the code; reported in every summary.
inline constexpr const char* kVersion = "0.1.0";
}  // namespace snowdem
