// vn/error.hpp's text helpers: which bytes are UTF-8 (RFC 3629's table, by hand), and what
// a message echoes of a value that is not.
#include <gtest/gtest.h>

#include <vn/error.hpp>

namespace {

TEST(Utf8, TheLengthOfEachCharacterOrZeroWhereNoneStarts) {
  using vn::utf8_char_length;
  EXPECT_EQ(utf8_char_length("a", 0), 1u);
  EXPECT_EQ(utf8_char_length("\xc3\xa9", 0), 2u);          // é U+00E9
  EXPECT_EQ(utf8_char_length("\xe2\x80\xa6", 0), 3u);      // … U+2026
  EXPECT_EQ(utf8_char_length("\xf0\x9f\x9a\x81", 0), 4u);  // U+1F681, a helicopter
  EXPECT_EQ(utf8_char_length("\xf4\x8f\xbf\xbf", 0), 4u);  // U+10FFFF, the last
  EXPECT_EQ(utf8_char_length("\xff", 0), 0u);              // never in UTF-8
  EXPECT_EQ(utf8_char_length("\xe9", 0), 0u);              // Latin-1 é
  EXPECT_EQ(utf8_char_length("\xa9", 0), 0u);              // a continuation byte alone
  EXPECT_EQ(utf8_char_length("\xc0\xaf", 0), 0u);          // '/' written in two bytes (overlong)
  EXPECT_EQ(utf8_char_length("\xe0\x80\xaf", 0), 0u);      // the same in three
  EXPECT_EQ(utf8_char_length("\xed\xa0\x80", 0), 0u);      // U+D800, a surrogate
  EXPECT_EQ(utf8_char_length("\xf4\x90\x80\x80", 0), 0u);  // U+110000, past the last
  EXPECT_EQ(utf8_char_length("\xe2\x80", 0), 0u);          // cut short
}

TEST(Utf8, TheFirstByteThatIsNotUtf8) {
  EXPECT_EQ(vn::first_non_utf8("plain"), 5u);
  EXPECT_EQ(vn::first_non_utf8("caf\xc3\xa9"), 5u);
  EXPECT_EQ(vn::first_non_utf8("n\xff"), 1u);
  EXPECT_EQ(vn::first_non_utf8("a\xc3\xa9\xe9z"), 3u);
}

TEST(Shorten, AByteThatIsNotUtf8IsWrittenAsItsHexSoTheMessageIsUtf8) {
  EXPECT_EQ(vn::shorten("n\xff"), "n\\xff");
  EXPECT_EQ(vn::shorten("caf\xc3\xa9\t!"), "caf\xc3\xa9\\t!");
  const std::string shown = vn::shorten(std::string(100, '\xe9'));
  EXPECT_EQ(vn::first_non_utf8(shown), shown.size()) << shown;
}

}  // namespace
