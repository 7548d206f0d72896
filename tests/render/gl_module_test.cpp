// The loader of libsnowdem_gl.so: where it looks, what it says when the module
// is missing or is not ours, and that the built module loads and draws.
#include "render/gl_module.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace snowdem::render {
namespace {

/// Sets an environment variable for the life of the object, then restores it.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        if (value) setenv(name, value, 1);
        else unsetenv(name);
    }
    ~ScopedEnv() {
        if (old_) setenv(name_, old_->c_str(), 1);
        else unsetenv(name_);
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    const char* name_;
    std::optional<std::string> old_;
};

TEST(GlModule, EnvironmentVariableIsTheOnlyPathTried) {
    const ScopedEnv env(kGlModuleEnv, "/opt/elsewhere/libsnowdem_gl.so");
    const auto candidates = gl_module_candidates();
    ASSERT_EQ(candidates.size(), 1u);
    EXPECT_EQ(candidates[0], "/opt/elsewhere/libsnowdem_gl.so");
}

TEST(GlModule, LooksBesideTheExecutableFirstAndFindsTheBuiltModule) {
    const ScopedEnv env(kGlModuleEnv, nullptr);
    const auto candidates = gl_module_candidates();
    ASSERT_GE(candidates.size(), 2u);
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe");
    EXPECT_EQ(candidates[0], exe.parent_path() / kGlModuleFile);
    bool found = false;
    for (const auto& p : candidates) {
        EXPECT_EQ(p.filename(), kGlModuleFile) << p;
        found = found || std::filesystem::exists(p);
    }
    EXPECT_TRUE(found) << "none of the candidates exists (is snowdem_gl built?)";
}

TEST(GlModule, MissingModuleIsAnErrorNamingThePathAndTheReason) {
    const GlModuleLoad m = open_gl_module({"/nonexistent/libsnowdem_gl.so", "/nonexistent2/libsnowdem_gl.so"});
    EXPECT_EQ(m.create, nullptr);
    EXPECT_NE(m.error.find("/nonexistent/libsnowdem_gl.so: "), std::string::npos) << m.error;
    EXPECT_NE(m.error.find("/nonexistent2/libsnowdem_gl.so: "), std::string::npos) << m.error;
    EXPECT_NE(m.error.find("No such file"), std::string::npos) << m.error;  // dlerror()'s reason
    EXPECT_NE(m.error.find(kGlModuleEnv), std::string::npos) << m.error;   // how to fix it
}

TEST(GlModule, LibraryWithoutTheFactoryIsRefusedByName) {
    const GlModuleLoad m = open_gl_module({"libm.so.6"});
    EXPECT_EQ(m.create, nullptr);
    EXPECT_NE(m.error.find(kGlBackendFactorySymbol), std::string::npos) << m.error;
}

TEST(GlModule, BuiltModuleMakesABackendThatDraws) {
    const ScopedEnv env(kGlModuleEnv, nullptr);
    const GlModuleLoad m = open_gl_module(gl_module_candidates());
    ASSERT_NE(m.create, nullptr) << m.error;
    EXPECT_EQ(m.path.filename(), kGlModuleFile);
    const std::unique_ptr<GlBackend> backend = make_gl_backend(16, 8);
    GlScene scene;
    scene.background = {10, 200, 30, 255};
    const std::uint8_t* pixels = backend->draw(scene);  // nothing but the clear colour
    ASSERT_NE(pixels, nullptr);
    for (int k = 0; k < 16 * 8; ++k) {
        ASSERT_EQ(pixels[4 * k + 0], 10) << "pixel " << k;
        ASSERT_EQ(pixels[4 * k + 1], 200) << "pixel " << k;
        ASSERT_EQ(pixels[4 * k + 2], 30) << "pixel " << k;
    }
    EXPECT_NE(backend->renderer().find("llvmpipe"), std::string::npos);
}

}  // namespace
}  // namespace snowdem::render
