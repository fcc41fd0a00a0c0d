// app/html_report.h: base64 against RFC 4648's test vectors (section 10), HTML escaping, and
// a page that holds its image inline and no script.

#include "app/html_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

namespace balance::app {
namespace {
namespace BALANCE_UNITY_ID {

TEST(HtmlReport, Base64MatchesRfc4648) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(HtmlReport, TextIsEscapedAndImagesAreInline) {
  EXPECT_EQ(htmlEscape("<a href=\"x\">&</a>"), "&lt;a href=&quot;x&quot;&gt;&amp;&lt;/a&gt;");
  const std::string png = ::testing::TempDir() + "html_report_" + std::to_string(::getpid());
  std::ofstream(png, std::ios::binary) << "foobar";
  HtmlPage page("S<1>");
  page.table({"a"}, {{"<b>"}});
  page.image(png, "x");
  const std::string h = page.html();
  EXPECT_NE(h.find("<title>S&lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(h.find("<td>&lt;b&gt;</td>"), std::string::npos);
  EXPECT_NE(h.find("src=\"data:image/png;base64,Zm9vYmFy\""), std::string::npos);
  EXPECT_EQ(h.find("<script"), std::string::npos);
  std::remove(png.c_str());
  EXPECT_THROW(page.image(png, "gone"), std::runtime_error);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::app
