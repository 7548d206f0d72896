// The store cannot write: its file system is read-only when the server starts
// and turns writable under it (a tmpfs remounted; needs mount permission, as
// root here and in CI; skipped otherwise), or
// the server's files may not grow (RLIMIT_FSIZE, no privilege needed: the
// "disk full" a test can make anywhere). Writes answer 503 problem+json with
// Retry-After, reads and /healthz keep answering, nothing crashes, and writes
// succeed again once the store can write.
#include "harden_support.h"
#include "server_fixture.h"
#include "tmpfs_mount.h"

#include <signal.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace snowdem::test {
namespace {

using nlohmann::json;

/// Posts `n` tiny runs; expects each 202 or 503 problem+json; returns the 503 count.
int count_unavailable(httplib::Client& c, int n) {
    int unavailable = 0;
    for (int i = 0; i < n; ++i) {
        auto res = c.Post("/v1/runs", tiny_run().dump(), "application/json");
        if (!res) {
            ADD_FAILURE() << "no answer (did the server crash?)";
            return unavailable;
        }
        EXPECT_TRUE(res->status == 202 || res->status == 503) << res->status << " " << res->body;
        if (res->status == 503) {
            ++unavailable;
            EXPECT_EQ(res->get_header_value("Content-Type"), "application/problem+json");
            EXPECT_FALSE(res->get_header_value("Retry-After").empty());
            EXPECT_EQ(json::parse(res->body)["status"], 503);
        }
    }
    return unavailable;
}

class ReadOnlyStoreTest : public ServerTest {
protected:
    void SetUp() override {
        if (!tmpfs_.mount(dir_.file("store"), "16m"))
            GTEST_SKIP() << "cannot mount a tmpfs here (needs CAP_SYS_ADMIN); the file-size test covers a store that cannot write";
    }
    void TearDown() override { stop_server(); }  // before the tmpfs goes
    bool remount(bool read_only) { return tmpfs_.remount(read_only); }
    TmpfsMount tmpfs_;
};

TEST_F(ReadOnlyStoreTest, ServerOnAReadOnlyStoreAnswers503ToWritesAndRecovers) {
    // A real read-only file system, not a simulated fault: root ignores file
    // modes, but not a read-only mount. A file system with a file open for
    // writing cannot be remounted read-only (EBUSY), so the store turns
    // read-only between two lives of the server, as after a disk remounted ro
    // on errors, and back while the second one serves. The first life ends
    // cleanly, so no -wal/-shm is left: the read-only open must do without.
    const std::string path = tmpfs_.path() + "/snowdem.db";
    start_server(test_serve_options(path, 0));
    auto first = post_json("/v1/runs", tiny_run());
    ASSERT_TRUE(first);
    ASSERT_EQ(first->status, 202);
    stop_server();
    const long before = count_rows(path, "runs");

    ASSERT_TRUE(remount(true)) << "remount read-only failed: " << std::strerror(errno);
    ASSERT_NO_THROW(start_server(test_serve_options(path, 0))) << "serve must start on a read-only store";
    ASSERT_TRUE(app_ && app_->is_running());
    EXPECT_EQ(count_unavailable(http(), 10), 10);
    auto refused = post_json("/v1/runs", tiny_run());
    ASSERT_TRUE(refused);
    EXPECT_NE(refused->body.find("read-only"), std::string::npos) << refused->body;
    auto cancel = http().Post("/v1/runs/1:cancel");
    ASSERT_TRUE(cancel);
    EXPECT_EQ(cancel->status, 503) << cancel->body;
    auto health = http().Get("/healthz");
    ASSERT_TRUE(health);
    EXPECT_EQ(health->status, 200);
    auto ready = http().Get("/readyz");
    ASSERT_TRUE(ready);
    EXPECT_EQ(ready->status, 503) << ready->body;  // cannot accept work
    EXPECT_NE(ready->body.find("read-only"), std::string::npos) << ready->body;
    auto read = http().Get("/v1/runs/1");  // reads are served from the read-only file
    ASSERT_TRUE(read);
    EXPECT_EQ(read->status, 200) << read->body;
    EXPECT_EQ(json::parse(read->body)["status"], "queued");
    auto list = http().Get("/v1/runs");
    ASSERT_TRUE(list);
    EXPECT_EQ(list->status, 200) << list->body;

    // Writable again, same server: a write is accepted within a few reopen
    // intervals (clients retry after Retry-After); until then only 503s.
    ASSERT_TRUE(remount(false));
    int status = 0;
    ASSERT_TRUE(wait_for([&] {
        auto again = post_json("/v1/runs", tiny_run());
        if (!again) return false;
        status = again->status;
        EXPECT_TRUE(status == 202 || status == 503) << status << " " << again->body;
        return status == 202;
    }, 10.0)) << "the server never accepted a write after the store became writable (last " << status << ")";
    auto cancelled = http().Post("/v1/runs/1:cancel");
    ASSERT_TRUE(cancelled);
    EXPECT_EQ(cancelled->status, 200) << cancelled->body;
    auto ready_again = http().Get("/readyz");
    ASSERT_TRUE(ready_again);
    EXPECT_EQ(ready_again->status, 200) << ready_again->body;
    stop_server();
    EXPECT_EQ(count_rows(path, "runs"), before + 1);
    EXPECT_EQ(integrity_check(path), "ok");
}

TEST(FileSizeLimitTest, ServerThatCannotGrowItsFilesAnswers503AndRecovers) {
    TempDir dir;
    const std::string path = dir.file("snowdem.db");
    // A write past RLIMIT_FSIZE raises SIGXFSZ (default: core dump); ignored, the
    // write fails with EFBIG as a full disk fails with ENOSPC. The child inherits it.
    ::signal(SIGXFSZ, SIG_IGN);
    ServeProcess serve(path, {"--workers", "0"});
    ASSERT_TRUE(serve.started());
    httplib::Client c("127.0.0.1", serve.port());
    c.set_read_timeout(10, 0);
    EXPECT_EQ(count_unavailable(c, 1), 0);

    // files may not grow beyond their size now
    std::uintmax_t largest = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir.path()))
        largest = std::max(largest, e.file_size());
    rlimit tight{static_cast<rlim_t>(largest), static_cast<rlim_t>(RLIM_INFINITY)};
    ASSERT_EQ(::prlimit(serve.child().pid(), RLIMIT_FSIZE, &tight, nullptr), 0);
    EXPECT_GT(count_unavailable(c, 40), 0);  // the WAL may reuse some space first
    auto health = c.Get("/healthz");
    ASSERT_TRUE(health);
    EXPECT_EQ(health->status, 200);
    EXPECT_TRUE(serve.child().running());

    rlimit open{static_cast<rlim_t>(RLIM_INFINITY), static_cast<rlim_t>(RLIM_INFINITY)};
    ASSERT_EQ(::prlimit(serve.child().pid(), RLIMIT_FSIZE, &open, nullptr), 0);
    EXPECT_EQ(count_unavailable(c, 3), 0);
    serve.child().signal(SIGTERM);
    EXPECT_EQ(serve.child().wait(20), 0);
    EXPECT_EQ(integrity_check(path), "ok");
    ::signal(SIGXFSZ, SIG_DFL);
}

}  // namespace
}  // namespace snowdem::test
