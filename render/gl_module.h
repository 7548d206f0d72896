#pragma once
// Loading libsnowdem_gl.so, the GL backend of the frame renderer, with
// dlopen() when the first renderer is made. Until then the process maps
// neither libOSMesa nor libLLVM (~43 MiB resident), so `snowdem bench` and runs
// without frames never pay for them.
#include "gl_backend.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace snowdem::render {

/// File name of the module.
inline constexpr const char* kGlModuleFile = "libsnowdem_gl.so";
/// Environment variable that names the module's path; when set, the only place tried.
inline constexpr const char* kGlModuleEnv = "SNOWDEM_GL_MODULE";

/// Where the module is looked for, in order, without duplicates: $SNOWDEM_GL_MODULE
/// alone when set and not empty; else beside the executable (/proc/self/exe),
/// the install layout relative to it (bin/ -> lib/snowdem/), the build tree
/// this code was built in, and the install prefix.
std::vector<std::filesystem::path> gl_module_candidates();

/// The result of trying the candidates in order: the first that loads and
/// exports kGlBackendFactorySymbol. A loaded module is never unloaded.
struct GlModuleLoad {
    GlBackendFactory* create = nullptr;  ///< null when none loaded
    std::filesystem::path path;          ///< the one loaded
    std::string error;                   ///< when none: every path tried and dlerror()'s reason
};
GlModuleLoad open_gl_module(const std::vector<std::filesystem::path>& candidates);

/// A new backend of width x height px, current in the calling thread. Loads
/// the module on first use (thread-safe; a failed load is tried again by the
/// next call). Throws std::runtime_error naming the paths tried and why each
/// failed, or the backend's own error.
std::unique_ptr<GlBackend> make_gl_backend(int width, int height);

}  // namespace snowdem::render
