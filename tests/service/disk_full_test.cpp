// A full disk under the database: writes answer 503 problem+json, reads keep
// working, nothing crashes, and writes succeed again once space returns.
// Needs permission to mount a small tmpfs (root); skipped otherwise.
#include "server_fixture.h"
#include "tmpfs_mount.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace snowdem::test {
namespace {

using nlohmann::json;

class DiskFullTest : public ServerTest {
protected:
    void SetUp() override {
        if (!tmpfs_.mount(dir_.file("small"), "4m")) GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
    }
    void TearDown() override { stop_server(); }  // before the tmpfs goes
    TmpfsMount tmpfs_;
};

/// Fills the file system at `dir` until a write fails.
void fill(const std::string& path) {
    std::ofstream out(path, std::ios::binary);
    const std::string block(64 * 1024, 'x');
    while (out.write(block.data(), static_cast<std::streamsize>(block.size()))) out.flush();
    std::string small(512, 'x');
    for (int i = 0; i < 64 && out; ++i) out.write(small.data(), 512).flush();
}

TEST_F(DiskFullTest, WritesAnswer503AndRecoverWhenSpaceReturns) {
    start_server(test_serve_options(tmpfs_.path() + "/snowdem.db", 0));
    auto first = post_json("/v1/runs", tiny_run());
    ASSERT_TRUE(first);
    ASSERT_EQ(first->status, 202);

    fill(tmpfs_.path() + "/filler");
    int unavailable = 0;
    for (int i = 0; i < 20; ++i) {  // the WAL may still hold a few free pages
        auto res = post_json("/v1/runs", tiny_run());
        ASSERT_TRUE(res);
        ASSERT_TRUE(res->status == 202 || res->status == 503) << res->status << " " << res->body;
        if (res->status == 503) {
            ++unavailable;
            EXPECT_EQ(res->get_header_value("Content-Type"), "application/problem+json");
            EXPECT_FALSE(res->get_header_value("Retry-After").empty());
        }
    }
    EXPECT_GT(unavailable, 0);
    auto read = http().Get("/v1/runs/1");
    ASSERT_TRUE(read);
    EXPECT_EQ(read->status, 200);

    std::filesystem::remove(tmpfs_.path() + "/filler");
    auto again = post_json("/v1/runs", tiny_run());
    ASSERT_TRUE(again);
    EXPECT_EQ(again->status, 202) << again->body;
    service::Db db(tmpfs_.path() + "/snowdem.db");
    auto check = db.prepare("PRAGMA integrity_check");
    ASSERT_TRUE(check.step());
    EXPECT_EQ(check.text(0), "ok");
}

}  // namespace
}  // namespace snowdem::test
