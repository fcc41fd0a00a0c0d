#pragma once
// A self-contained HTML page (app/cmd_report.cpp): headings, paragraphs, tables and PNG
// images embedded as base64 data: URIs, one inline style sheet, no script and nothing fetched
// from the network, so the file reads the same anywhere, offline, and in a mail attachment.

#include <string>
#include <vector>

namespace balance::app {

std::string htmlEscape(const std::string& text);
// RFC 4648 base64 (with padding).
std::string base64(const std::string& bytes);

class HtmlPage {
 public:
  explicit HtmlPage(std::string title);
  void heading(const std::string& text, int level = 2);
  void paragraph(const std::string& text);
  // A definition table of name / value pairs.
  void facts(const std::vector<std::pair<std::string, std::string>>& rows);
  void table(const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows);
  // A PNG file's bytes embedded (throws std::runtime_error naming the file if unreadable).
  void image(const std::string& png_path, const std::string& alt);
  std::string html() const;

 private:
  std::string title_;
  std::string body_;
};

}  // namespace balance::app
