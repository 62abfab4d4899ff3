#include "core/common/safe_text.h"

#include <string>

#include <gtest/gtest.h>

namespace zermelo::core {
namespace {

TEST(SafeTextTest, PrintableUtf8PassesUnchanged) {
  EXPECT_EQ(EscapeText("GoM 2026-12-17 Øresund 北"), "GoM 2026-12-17 Øresund 北");
  EXPECT_EQ(QuoteText("rtofs"), "'rtofs'");
}

TEST(SafeTextTest, ControlCharactersBecomeEscapesOnOneLine) {
  const std::string forged = "id\n[2026-12-17 00:00:00] [info] forged\r\t\x1b[31m\x7f\\";
  const std::string escaped = EscapeText(forged);
  EXPECT_EQ(escaped.find('\n'), std::string::npos);
  EXPECT_EQ(escaped.find('\x1b'), std::string::npos);
  EXPECT_EQ(escaped, "id\\n[2026-12-17 00:00:00] [info] forged\\r\\t\\x1b[31m\\x7f\\\\");
}

TEST(SafeTextTest, C1ControlsAreEscaped) {
  // U+009B is CSI: a terminal reads it as ESC [.
  EXPECT_EQ(EscapeText("a\xc2\x9b"
                       "31mb"),
            "a\\xc2\\x9b31mb");
  EXPECT_EQ(EscapeText("\xc2\xa0"), "\xc2\xa0");  // U+00A0 is printable
}

TEST(SafeTextTest, InvalidUtf8BytesAreEscapedAndTheResultIsValid) {
  const std::string bad =
      "f\xff\xfe"
      "e\xc0\xaf"
      "\xed\xa0\x80"
      "\xf4\x90\x80\x80"
      "\xe2\x82";
  EXPECT_FALSE(IsValidUtf8(bad));
  const std::string escaped = EscapeText(bad);
  EXPECT_TRUE(IsValidUtf8(escaped));
  EXPECT_EQ(escaped.substr(0, 10), "f\\xff\\xfee");
  EXPECT_NE(escaped.find("\\xc0\\xaf"), std::string::npos);       // overlong '/'
  EXPECT_NE(escaped.find("\\xed\\xa0\\x80"), std::string::npos);  // surrogate
  EXPECT_NE(escaped.find("\\xe2\\x82"), std::string::npos);       // cut short
}

TEST(SafeTextTest, ValidUtf8IsRecognised) {
  EXPECT_TRUE(IsValidUtf8(""));
  EXPECT_TRUE(IsValidUtf8("plain"));
  EXPECT_TRUE(IsValidUtf8("\xf0\x9f\x8c\x8a"));   // U+1F30A
  EXPECT_TRUE(IsValidUtf8("\xf4\x8f\xbf\xbf"));   // U+10FFFF
  EXPECT_FALSE(IsValidUtf8("\xf4\x90\x80\x80"));  // past U+10FFFF
  EXPECT_FALSE(IsValidUtf8("\xe0\x80\xaf"));      // overlong
}

TEST(SafeTextTest, LongInputIsCutAndSaysHowMuchWasLeft) {
  const std::string megabyte(1 << 20, 'a');
  const std::string escaped = EscapeText(megabyte, 100);
  EXPECT_EQ(escaped, std::string(100, 'a') + "...(1048476 more bytes)");
  EXPECT_EQ(EscapeText("abc", 3), "abc");
  EXPECT_EQ(EscapeText("abcd", 3), "abc...(1 more bytes)");
}

TEST(SafeTextTest, CutNeverSplitsAMultibyteCharacter) {
  const std::string escaped = EscapeText("aé", 2);  // 'é' is two bytes, starting at byte 1
  EXPECT_TRUE(IsValidUtf8(escaped));
  EXPECT_EQ(escaped, "aé");  // the whole character is kept once begun
}

}  // namespace
}  // namespace zermelo::core
