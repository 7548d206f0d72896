// Route templates against paths, and page tokens.
#include "service/api/api_types.h"
#include "service/api/page_token.h"

#include <gtest/gtest.h>

namespace snowdem::test {
namespace {

using service::match_route;

std::optional<std::vector<std::string>> match(const std::string& t, const std::string& p) {
    std::vector<std::string> params;
    if (!match_route(t, p, &params)) return std::nullopt;
    return params;
}

TEST(RouteMatch, LiteralsPlaceholdersAndSuffixes) {
    EXPECT_EQ(match("/v1/runs", "/v1/runs"), std::vector<std::string>{});
    EXPECT_FALSE(match("/v1/runs", "/v1/runs/"));
    EXPECT_EQ(match("/v1/runs/{id}", "/v1/runs/42"), std::vector<std::string>{"42"});
    EXPECT_FALSE(match("/v1/runs/{id}", "/v1/runs/"));
    EXPECT_FALSE(match("/v1/runs/{id}", "/v1/runs/4/x"));
    EXPECT_EQ(match("/v1/runs/{id}:cancel", "/v1/runs/7:cancel"), std::vector<std::string>{"7"});
    EXPECT_FALSE(match("/v1/runs/{id}:cancel", "/v1/runs/:cancel"));
    EXPECT_FALSE(match("/v1/runs/{id}:cancel", "/v1/runs/7"));
    EXPECT_EQ(match("/v1/runs/{id}/frames/{n}.png", "/v1/runs/3/frames/12.png"),
              (std::vector<std::string>{"3", "12"}));
    EXPECT_EQ(match("/v1/runs/{id}/frames/{n}.png", "/v1/runs/3/frames/...png"),
              (std::vector<std::string>{"3", ".."}));  // matched, then refused as not a number
    EXPECT_FALSE(match("/v1/runs/{id}/frames/{n}.png", "/v1/runs/3/frames/../x.png"));
    EXPECT_FALSE(match("/v1/runs/{id}/frames/{n}.png", "/v1/runs/3/frames/.png"));
}

TEST(RouteMatch, LongPathsAreLinear) {
    const std::string long_id(1 << 20, '9');
    EXPECT_EQ(match("/v1/runs/{id}", "/v1/runs/" + long_id)->at(0).size(), long_id.size());
    EXPECT_FALSE(match("/v1/runs/{id}:cancel", "/v1/runs/" + long_id));
}

TEST(PageToken, RoundTripsAndRefusesForgeries) {
    const auto t = service::encode_page_token({1234, "queued/"});
    const auto back = service::decode_page_token(t);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->after_id, 1234);
    EXPECT_EQ(back->filter, "queued/");
    for (const char* bad : {"", "!!!!", "djE6", "eDox", "djE6LTE6"})  // "", junk, "v1:", "x:1", "v1:-1:"
        EXPECT_FALSE(service::decode_page_token(bad)) << bad;
}

}  // namespace
}  // namespace snowdem::test
