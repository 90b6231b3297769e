// The report's page: one HTML file that opens from disk with no server and no network.
#include "html.h"

#include <mbm/error.h>

#include <fstream>
#include <iterator>

namespace mbm::report_detail {

namespace {

std::string base64(const std::string& in) {
  static const char* const k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(in[i]) << 16 | static_cast<unsigned char>(in[i + 1]) << 8 |
                       static_cast<unsigned char>(in[i + 2]);
    out += k[v >> 18 & 63];
    out += k[v >> 12 & 63];
    out += k[v >> 6 & 63];
    out += k[v & 63];
  }
  if (i < in.size()) {
    unsigned v = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
    out += k[v >> 18 & 63];
    out += k[v >> 12 & 63];
    out += i + 1 < in.size() ? k[v >> 6 & 63] : '=';
    out += '=';
  }
  return out;
}

const char* const kStyle = R"(
body { font-family: "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; margin: 0; color: #222; background: #fafafa; }
header { background: #1f3a5f; color: white; padding: 14px 28px; }
header h1 { margin: 0; font-size: 22px; font-weight: 600; }
header p { margin: 4px 0 0; opacity: 0.85; font-size: 13px; }
nav { padding: 8px 28px; background: #eef2f7; border-bottom: 1px solid #d5dde8; font-size: 13px; }
nav a { margin-right: 14px; color: #1f3a5f; text-decoration: none; }
main { padding: 6px 28px 40px; }
section { background: white; border: 1px solid #e2e6ec; border-radius: 6px; margin: 18px 0; padding: 4px 20px 16px; }
h2 { font-size: 18px; color: #1f3a5f; border-bottom: 1px solid #e2e6ec; padding-bottom: 6px; }
table { border-collapse: collapse; font-size: 13px; margin: 8px 0; }
th, td { border-bottom: 1px solid #e6e6e6; padding: 4px 10px; text-align: right; white-space: nowrap; }
th { background: #f3f5f8; font-weight: 600; white-space: normal; }
td:first-child, th:first-child, table.info td, table.info th { text-align: left; }
tr.best td { background: #e8f4ea; font-weight: 600; }
tr.worse td { background: #fbe9e7; }
tr.better td { background: #e8f4ea; }
.ci { display: block; color: #777; font-weight: normal; font-size: 11px; }
.verdict { font-size: 14px; }
figure { display: inline-block; width: calc(50% - 22px); min-width: 420px; margin: 10px 18px 10px 0; vertical-align: top; }
figure img { width: 100%; height: auto; border: 1px solid #eee; }
.scroll { overflow-x: auto; }
.tall { max-height: 480px; overflow-y: auto; }
figcaption { font-size: 12px; color: #555; }
figcaption a { color: #1f3a5f; }
code { font-size: 12px; }
table.info td { white-space: normal; }
table.info td code { word-break: break-all; }
)";

}  // namespace

std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  return out;
}

void Html::begin(const std::string& title) { title_ = title; }

void Html::section(const std::string& heading, const std::string& id, const std::string& body) {
  contents_.emplace_back(heading, id);
  body_ += "<section id=\"" + esc(id) + "\"><h2>" + esc(heading) + "</h2>\n" + body + "\n</section>\n";
}

std::string Html::plot(const Plot& p) const {
  const std::string f = "plots/" + p.name;
  return "<figure id=\"plot-" + esc(p.name) + "\">@@PLOT:" + p.name + "@@<figcaption>" + esc(p.title) +
         " · <a href=\"" + esc(f) + ".png\">PNG</a> · <a href=\"" + esc(f) + ".svg\">SVG</a> · <a href=\"" + esc(f) +
         ".gp\">gnuplot</a> · <a href=\"" + esc(f) + ".dat\">data</a></figcaption></figure>\n";
}

std::string Html::finish(const std::vector<Plot>& plots, const std::filesystem::path& dir) const {
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + esc(title_) +
                     "</title><style>" + kStyle + "</style></head><body>\n<header><h1>" + esc(title_) +
                     "</h1><p>Benchmark results read by mbm report</p></header>\n<nav>";
  for (const auto& [heading, id] : contents_) page += "<a href=\"#" + esc(id) + "\">" + esc(heading) + "</a>";
  page += "</nav>\n<main>\n" + body_ + "</main></body></html>\n";
  for (const Plot& p : plots) {
    const std::string token = "@@PLOT:" + p.name + "@@";
    const auto at = page.find(token);
    if (at == std::string::npos) continue;
    std::ifstream in(dir / (p.name + ".svg"), std::ios::binary);
    if (!in) throw InputError((dir / (p.name + ".svg")).string(), "", "expected the plot gnuplot drew, cannot read it");
    const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    page.replace(at, token.size(),
                 "<img alt=\"" + esc(p.title) + "\" src=\"data:image/svg+xml;base64," +
                     base64(svg) + "\">");
  }
  return page;
}

}  // namespace mbm::report_detail
