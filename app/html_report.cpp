#include "app/html_report.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace balance::app {

std::string htmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                       static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += k[v >> 18 & 63];
    out += k[v >> 12 & 63];
    out += k[v >> 6 & 63];
    out += k[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += k[v >> 18 & 63];
    out += k[v >> 12 & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v =
        static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += k[v >> 18 & 63];
    out += k[v >> 12 & 63];
    out += k[v >> 6 & 63];
    out += '=';
  }
  return out;
}

HtmlPage::HtmlPage(std::string title) : title_(std::move(title)) {
  heading(title_, 1);
}

void HtmlPage::heading(const std::string& text, int level) {
  const std::string h = "h" + std::to_string(level);
  body_ += "<" + h + ">" + htmlEscape(text) + "</" + h + ">\n";
}

void HtmlPage::paragraph(const std::string& text) {
  body_ += "<p>" + htmlEscape(text) + "</p>\n";
}

void HtmlPage::facts(const std::vector<std::pair<std::string, std::string>>& rows) {
  body_ += "<table class=\"facts\">\n";
  for (const auto& [k, v] : rows)
    body_ += "<tr><th>" + htmlEscape(k) + "</th><td>" + htmlEscape(v) + "</td></tr>\n";
  body_ += "</table>\n";
}

void HtmlPage::table(const std::vector<std::string>& header,
                     const std::vector<std::vector<std::string>>& rows) {
  body_ += "<table>\n<tr>";
  for (const auto& h : header) body_ += "<th>" + htmlEscape(h) + "</th>";
  body_ += "</tr>\n";
  for (const auto& r : rows) {
    body_ += "<tr>";
    for (const auto& c : r) body_ += "<td>" + htmlEscape(c) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
}

void HtmlPage::image(const std::string& png_path, const std::string& alt) {
  std::ifstream f(png_path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read the figure " + png_path);
  std::stringstream s;
  s << f.rdbuf();
  body_ += "<figure><img alt=\"" + htmlEscape(alt) + "\" src=\"data:image/png;base64," +
           base64(s.str()) + "\"><figcaption>" + htmlEscape(alt) + "</figcaption></figure>\n";
}

std::string HtmlPage::html() const {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         htmlEscape(title_) +
         "</title>\n<style>\nbody { font-family: DejaVu Sans, sans-serif; margin: 2em; max-width: "
         "980px; }\ntable { border-collapse: collapse; margin: 0.5em 0 1.5em; font-size: 90%; }\n"
         "th, td { border: 1px solid #bbb; padding: 0.2em 0.6em; text-align: left; }\n"
         "table.facts th { background: #eee; }\nimg { max-width: 100%; }\n"
         "figcaption { font-size: 85%; color: #444; }\n</style>\n</head>\n<body>\n" +
         body_ + "</body>\n</html>\n";
}

}  // namespace balance::app
