#include "core/common/utf8.h"

#include <gtest/gtest.h>

namespace cogddn::core {
namespace {

const std::string kFffd = "\xEF\xBF\xBD";

TEST(Utf8Excerpt, KeepsValidTextAndReplacesEachBadByte) {
  EXPECT_EQ(utf8_excerpt("plain text"), "plain text");
  EXPECT_EQ(utf8_excerpt("caf\xC3\xA9 \xE6\xB0\xB4 \xF0\x9F\x8D\xB5"),
            "caf\xC3\xA9 \xE6\xB0\xB4 \xF0\x9F\x8D\xB5");
  EXPECT_EQ(utf8_excerpt("a\x8E\xFF"
                         "b"),
            "a" + kFffd + kFffd + "b");
  // a lead byte without its continuation, an overlong '/', a surrogate, beyond U+10FFFF
  EXPECT_EQ(utf8_excerpt("\xC3("), kFffd + "(");
  EXPECT_EQ(utf8_excerpt("\xC0\xAF"), kFffd + kFffd);
  EXPECT_EQ(utf8_excerpt("\xED\xA0\x80"), kFffd + kFffd + kFffd);
  EXPECT_EQ(utf8_excerpt("\xF4\x90\x80\x80"), kFffd + kFffd + kFffd + kFffd);
  EXPECT_EQ(utf8_excerpt("\xE6\xB0"), kFffd + kFffd);
}

TEST(Utf8Excerpt, CutsAtACharacterBoundary) {
  const std::string water = "\xE6\xB0\xB4";  // three bytes
  EXPECT_EQ(utf8_excerpt("ab" + water, 4), "ab");
  EXPECT_EQ(utf8_excerpt("ab" + water, 5), "ab" + water);
  EXPECT_EQ(utf8_excerpt("abc", 0), "");
  EXPECT_EQ(utf8_excerpt("a\xFF", 3), "a");
}

TEST(JsonText, WritesInvalidUtf8AsReplacementCharacters) {
  const nlohmann::json j = {{"message", "no route GET /v1/\x8Eruns"}};
  EXPECT_THROW((void)j.dump(), nlohmann::json::type_error);
  const nlohmann::json back = nlohmann::json::parse(json_text(j));
  EXPECT_EQ(back["message"], "no route GET /v1/" + kFffd + "runs");
  EXPECT_EQ(json_text(nlohmann::json{{"a", 1}}, 2), "{\n  \"a\": 1\n}");
}

}  // namespace
}  // namespace cogddn::core
