// Strict parsing of untrusted text: every hostile input is a clean error.
#include "schema/field_rules.h"
#include "schema/json_text.h"
#include "schema/scenario_codec.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <chrono>

namespace snowdem::schema {
namespace {

using namespace test;  // the suite's helpers: test_support.h

/// decode_study_text of `text`, expected to fail with a document-level or pointer error.
std::vector<FieldError> text_errors(const std::string& text) {
    const auto d = decode_study_text(text);
    EXPECT_FALSE(d.ok()) << "accepted: " << text.substr(0, 200);
    EXPECT_FALSE(d.errors.empty());
    return d.errors;
}

TEST(JsonText, ValidTextDecodes) {
    const auto d = decode_study_text(R"({"boards": [{"name": "R5", "sidecut_radius_m": 5}]})");
    ASSERT_TRUE(d.ok()) << listed(d.errors);
    EXPECT_EQ(d.value->boards.at(0).sidecut_radius_m, 5.0);
}

TEST(JsonText, DuplicateKeyIsAnErrorWithItsPointer) {
    const auto errors = text_errors(R"({"snow": {"restitution": 0.3, "restitution": 0.9}, "boards": [{}]})");
    const FieldError* e = error_at(errors, "/snow/restitution");
    ASSERT_NE(e, nullptr) << listed(errors);
    EXPECT_EQ(e->message, "duplicate key \"restitution\"");
}

TEST(JsonText, EveryDuplicateKeyIsReported) {
    const auto errors = text_errors(R"({"boards": [{}, {"name": "a", "name": "a"}], "boards": [], "x": {"y": 1, "y": 2}})");
    EXPECT_NE(error_at(errors, "/boards/1/name"), nullptr) << listed(errors);
    EXPECT_NE(error_at(errors, "/boards"), nullptr) << listed(errors);
    EXPECT_NE(error_at(errors, "/x/y"), nullptr) << listed(errors);
    EXPECT_EQ(errors.size(), 3u) << listed(errors);
}

TEST(JsonText, NaNAndInfinityLiteralsAreErrors) {
    for (const char* text : {R"({"snow": {"restitution": NaN}, "boards": [{}]})",
                             R"({"snow": {"restitution": nan}, "boards": [{}]})",
                             R"({"run": {"duration_s": Infinity}, "boards": [{}]})",
                             R"({"run": {"duration_s": -Infinity}, "boards": [{}]})"}) {
        const auto errors = text_errors(text);
        ASSERT_EQ(errors.size(), 1u) << listed(errors);
        EXPECT_EQ(errors[0].pointer, "");
        EXPECT_NE(errors[0].message.find("NaN and Infinity are not JSON numbers"), std::string::npos)
            << text << " -> " << errors[0].message;
    }
}

TEST(JsonText, SyntaxErrorNamesLineAndColumn) {
    const auto errors = text_errors("{\n  \"name\": \"x\",\n  \"boards\": [{}],\n}");
    ASSERT_EQ(errors.size(), 1u) << listed(errors);
    EXPECT_EQ(errors[0].message.rfind("line 4, column 1: ", 0), 0u) << errors[0].message;
    EXPECT_EQ(errors[0].message.find("json.exception"), std::string::npos) << errors[0].message;
}

TEST(JsonText, TruncatedAndEmptyAndTrailingTextAreErrors) {
    for (const char* text : {"", "   ", "{", R"({"boards": [{}]} x)", R"({"boards": [{}]}{})", "\"boards\""}) {
        const auto errors = text_errors(text);
        EXPECT_FALSE(errors.empty()) << text;
    }
}

TEST(JsonText, DeepNestingIsAnErrorAndFast) {
    const auto start = std::chrono::steady_clock::now();
    for (const std::string& text : {std::string(100000, '['), "{\"boards\": [{}], \"x\": " + std::string(200000, '[') +
                                                                  std::string(200000, ']') + "}"}) {
        const auto errors = text_errors(text);
        ASSERT_EQ(errors.size(), 1u) << listed(errors);
        EXPECT_NE(errors[0].message.find("nesting deeper than 64"), std::string::npos) << errors[0].message;
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
    // the bound itself is fine: 64 levels parse (and then fail only as an unknown key)
    const std::string at_bound = "{\"boards\": [{}], \"x\": " + std::string(63, '[') + std::string(63, ']') + "}";
    const auto errors = text_errors(at_bound);
    EXPECT_NE(error_at(errors, "/x"), nullptr) << listed(errors);
}

TEST(JsonText, NumberBeyondDoubleRangeIsAnError) {
    const auto errors = text_errors(R"({"run": {"duration_s": 1e400}, "boards": [{}]})");
    ASSERT_EQ(errors.size(), 1u) << listed(errors);
    EXPECT_NE(errors[0].message.find("out of the range of a double"), std::string::npos) << errors[0].message;
    EXPECT_NE(errors[0].message.find("line 1"), std::string::npos) << errors[0].message;
}

TEST(JsonText, HugeIntegerLiteralIsARangeError) {
    const auto errors = text_errors(R"({"bed": {"layers": 123456789012345678901234567890}, "boards": [{}]})");
    const FieldError* e = error_at(errors, "/bed/layers");
    ASSERT_NE(e, nullptr) << listed(errors);
    EXPECT_NE(e->message.find("above the maximum 20"), std::string::npos) << e->message;
}

TEST(JsonText, TinyNumberUnderflowsToZeroAndIsJudgedByRange) {
    const auto errors = text_errors(R"({"run": {"duration_s": 1e-400}, "boards": [{}]})");
    ASSERT_NE(error_at(errors, "/run/duration_s"), nullptr) << listed(errors);
}

TEST(JsonText, IllFormedUtf8IsAnError) {
    const auto errors = text_errors("{\"name\": \"\xff\xfe\", \"boards\": [{}]}");
    ASSERT_EQ(errors.size(), 1u) << listed(errors);
    EXPECT_NE(errors[0].message.find("UTF-8"), std::string::npos) << errors[0].message;
    EXPECT_NO_THROW(encode_errors(errors).dump());
}

TEST(JsonText, CommentsAreNotJson) {
    text_errors("{\"boards\": [{}] /* c */}");
    text_errors("// c\n{\"boards\": [{}]}");
}

TEST(JsonText, ParseKeepsNonStudyDocuments) {
    const ParsedJson p = parse_json_text(R"({"a": [1, 2.5, "x", null, true, {"b": {}}]})");
    ASSERT_TRUE(p.ok()) << listed(p.errors);
    EXPECT_EQ(p.value, nlohmann::json::parse(R"({"a": [1, 2.5, "x", null, true, {"b": {}}]})"));
    EXPECT_TRUE(parse_json_text("[[[1]]]", 3).ok());
    EXPECT_FALSE(parse_json_text("[[[1]]]", 2).ok());
}

}  // namespace
}  // namespace snowdem::schema
