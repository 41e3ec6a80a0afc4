#include "orfield/pipeline/reports/run_report.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "../../io/markup_escape.hpp"
#include "orfield/io/atomic_file.hpp"

namespace fs = std::filesystem;

namespace orfield::pipeline {
namespace {

// Escaped text with **bold** and `code` spans.
std::string inlineHtml(std::string_view s) {
  std::string out;
  bool bold = false, code = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!code && s.substr(i, 2) == "**") {
      out += bold ? "</b>" : "<b>";
      bold = !bold;
      ++i;
    } else if (s[i] == '`') {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else {
      out += io::escapeMarkup(s.substr(i, 1));
    }
  }
  if (code) out += "</code>";
  if (bold) out += "</b>";
  return out;
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string t = trim(line);
  if (!t.empty() && t.front() == '|') t.erase(0, 1);
  if (!t.empty() && t.back() == '|') t.pop_back();
  std::stringstream ss(t);
  std::string cell;
  while (std::getline(ss, cell, '|')) out.push_back(trim(cell));
  return out;
}

bool isRule(const std::string& line) {
  return line.find("---") != std::string::npos &&
         line.find_first_not_of("|-: \t") == std::string::npos;
}

void table(std::ostringstream& html, const std::vector<std::string>& lines) {
  html << "<table>\n";
  const bool header = lines.size() >= 2 && isRule(lines[1]);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (header && i == 1) continue;
    const char* tag = header && i == 0 ? "th" : "td";
    html << "<tr>";
    for (const std::string& c : cells(lines[i])) {
      html << "<" << tag << ">" << inlineHtml(c) << "</" << tag << ">";
    }
    html << "</tr>\n";
  }
  html << "</table>\n";
}

// Report order: fused pictures, then by frame tag ("<seq>_<frame>"): paths, fields, plans.
int kindRank(const std::string& name) {
  if (name.find("_paths") != std::string::npos) return 0;
  if (name.find("_field_") != std::string::npos) return 1;
  return 2;
}

std::string frameTagOf(const std::string& name) {
  for (const char* marker : {"_paths", "_field_", "_plan_"}) {
    const auto k = name.find(marker);
    if (k != std::string::npos) return name.substr(0, k);
  }
  return "other";
}

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const char* kStyle =
    "body{font-family:sans-serif;margin:1.5em;max-width:1600px;color:#111}"
    "table{border-collapse:collapse;margin:0.5em 0 1.2em;font-size:0.85em}"
    "td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}"
    "td:first-child,th:first-child{text-align:left}th{background:#eee}"
    "h1{font-size:1.5em}h2{font-size:1.15em;margin-top:1.4em}"
    ".pics{display:flex;flex-wrap:wrap;gap:10px}"
    "figure{margin:0;width:460px}figure img{width:100%;border:1px solid #999}"
    "figcaption{font-size:0.75em;word-break:break-all}"
    "figure.wide{width:100%;max-width:900px}td{white-space:nowrap}";

void pictureSection(std::ostringstream& html, const std::vector<std::string>& pictures) {
  html << "<h1 id=\"pictures\">Pictures</h1>\n";
  if (pictures.empty()) html << "<p>No pictures in viz/.</p>\n";
  std::string group = "\x01";
  for (const std::string& p : pictures) {
    const std::string name = fs::path(p).stem().string();
    const bool fused = name.rfind("fused_", 0) == 0;
    const std::string g = fused ? "Fused trajectories" : "Frame " + frameTagOf(name);
    if (g != group) {
      if (group != "\x01") html << "</div>\n";
      html << "<h2>" << io::escapeMarkup(g) << "</h2>\n<div class=\"pics\">\n";
      group = g;
    }
    html << "<figure" << (fused ? " class=\"wide\"" : "") << "><a href=\"" << io::escapeMarkup(p)
         << "\"><img src=\"" << io::escapeMarkup(p) << "\" alt=\"" << io::escapeMarkup(name)
         << "\"></a><figcaption>" << io::escapeMarkup(p) << "</figcaption></figure>\n";
  }
  if (group != "\x01") html << "</div>\n";
}

}  // namespace

std::string markdownToHtml(std::string_view markdown) {
  std::ostringstream html;
  std::vector<std::string> rows;
  std::string paragraph;
  const auto flush = [&] {
    if (!rows.empty()) table(html, rows);
    rows.clear();
    if (!paragraph.empty()) html << "<p>" << inlineHtml(paragraph) << "</p>\n";
    paragraph.clear();
  };
  std::istringstream in{std::string(markdown)};
  std::string line;
  while (std::getline(in, line)) {
    const std::string t = trim(line);
    if (!t.empty() && t.front() == '|') {
      if (!paragraph.empty()) flush();
      rows.push_back(t);
      continue;
    }
    if (!rows.empty()) flush();
    if (t.empty()) {
      flush();
    } else if (t.front() == '#') {
      flush();
      const std::size_t level = std::min<std::size_t>(t.find_first_not_of('#'), 6);
      html << "<h" << level << ">" << inlineHtml(trim(t.substr(level))) << "</h" << level << ">\n";
    } else {
      paragraph += (paragraph.empty() ? "" : " ") + t;
    }
  }
  flush();
  return html.str();
}

std::vector<std::string> reportPictures(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "viz", ec)) {
    if (e.is_regular_file() && e.path().extension() == ".png") {
      names.push_back(e.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    const bool fa = a.rfind("fused_", 0) == 0, fb = b.rfind("fused_", 0) == 0;
    if (fa != fb) return fa;
    const std::string ta = frameTagOf(a), tb = frameTagOf(b);
    if (ta != tb) return ta < tb;
    if (kindRank(a) != kindRank(b)) return kindRank(a) < kindRank(b);
    return a < b;
  });
  std::vector<std::string> out;
  for (const std::string& n : names) out.push_back("viz/" + n);
  return out;
}

core::Status writeRunReport(const fs::path& dir) {
  const std::string summary = readText(dir / "summary.md");
  const std::string timing = readText(dir / "timing.md");
  std::string title = dir.filename().string();
  if (summary.rfind("# ", 0) == 0) title = trim(summary.substr(2, summary.find('\n') - 2));
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>"
       << io::escapeMarkup(title) << "</title><style>" << kStyle << "</style></head><body>\n"
       << "<p><a href=\"#pictures\">Pictures</a> | <a href=\"#timing\">Timing</a> | files: "
       << "<a href=\"summary.md\">summary.md</a>, <a href=\"results.csv\">results.csv</a>, "
       << "<a href=\"config.yaml\">config.yaml</a></p>\n";
  html << (summary.empty() ? "<h1>" + io::escapeMarkup(title) + "</h1><p>No summary.md.</p>\n"
                           : markdownToHtml(summary));
  html << "<div id=\"timing\"></div>\n" << markdownToHtml(timing);
  pictureSection(html, reportPictures(dir));
  html << "</body></html>\n";
  return io::writeFileAtomic(dir / "report.html", html.str());
}

}  // namespace orfield::pipeline
