#include "gl_module.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <system_error>

// Set by render/CMakeLists.txt.
#ifndef SNOWDEM_GL_MODULE_BUILD_PATH
#error "SNOWDEM_GL_MODULE_BUILD_PATH (the module in the build tree) must be defined"
#endif
#ifndef SNOWDEM_GL_MODULE_INSTALL_DIR
#error "SNOWDEM_GL_MODULE_INSTALL_DIR (the module's install dir) must be defined"
#endif
#ifndef SNOWDEM_GL_MODULE_FROM_BINDIR
#error "SNOWDEM_GL_MODULE_FROM_BINDIR (the install dir relative to the binary's) must be defined"
#endif

namespace snowdem::render {

std::vector<std::filesystem::path> gl_module_candidates() {
    if (const char* path = std::getenv(kGlModuleEnv); path && *path) return {path};
    std::vector<std::filesystem::path> out;
    const auto add = [&](const std::filesystem::path& p) {
        const std::filesystem::path normal = p.lexically_normal();
        if (std::find(out.begin(), out.end(), normal) == out.end()) out.push_back(normal);
    };
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        add(exe.parent_path() / kGlModuleFile);
        add(exe.parent_path() / SNOWDEM_GL_MODULE_FROM_BINDIR / kGlModuleFile);
    }
    add(SNOWDEM_GL_MODULE_BUILD_PATH);
    add(std::filesystem::path(SNOWDEM_GL_MODULE_INSTALL_DIR) / kGlModuleFile);
    return out;
}

GlModuleLoad open_gl_module(const std::vector<std::filesystem::path>& candidates) {
    GlModuleLoad out;
    std::string tried;
    for (const std::filesystem::path& path : candidates) {
        if (!tried.empty()) tried += "; ";
        // RTLD_LOCAL: OSMesa's GL symbols stay out of the global scope.
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* why = dlerror();
            const std::string reason = why ? why : "dlopen failed";
            // dlerror() names the file it could not open itself ("PATH: cannot open ...")
            tried += reason.rfind(path.string() + ":", 0) == 0 ? reason : path.string() + ": " + reason;
            continue;
        }
        dlerror();  // clear, then look the factory up
        void* symbol = dlsym(handle, kGlBackendFactorySymbol);
        if (!symbol) {
            const char* why = dlerror();
            tried += path.string() + ": " + (why ? why : "no symbol") + " (a module of another snowdem version?)";
            dlclose(handle);
            continue;
        }
        // Never dlclose()d: Mesa and LLVM are not made to be unloaded, and
        // LeakSanitizer's suppression (leak:libOSMesa.so) needs it mapped at exit.
        out.create = reinterpret_cast<GlBackendFactory*>(symbol);
        out.path = path;
        return out;
    }
    if (candidates.empty()) tried = "no path";
    out.error = std::string("cannot load the GL module ") + kGlModuleFile +
                " (it links OSMesa; needed to render frames): " + tried + "; point " + kGlModuleEnv +
                " at the module (when set, it is the only path tried)";
    return out;
}

std::unique_ptr<GlBackend> make_gl_backend(int width, int height) {
    static std::mutex mutex;
    static GlBackendFactory* create = nullptr;  // once loaded, for the life of the process
    GlBackendFactory* factory = nullptr;
    {
        std::lock_guard lock(mutex);
        if (!create) {
            const GlModuleLoad module = open_gl_module(gl_module_candidates());
            if (!module.create) throw std::runtime_error(module.error);
            create = module.create;
        }
        factory = create;
    }
    return std::unique_ptr<GlBackend>(factory(width, height));
}

}  // namespace snowdem::render
