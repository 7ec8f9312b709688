#include "report/html.h"

#include <cstdio>

namespace roadcalib {

std::string HtmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string HtmlHead(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
         HtmlEscape(title) +
         "</title>\n<style>\n"
         "body { font-family: system-ui, sans-serif; max-width: 1300px; margin: 1.5em auto; "
         "padding: 0 1em; color: #222; line-height: 1.45; }\n"
         "h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 2em; border-bottom: 1px solid #ccc; }\n"
         "figure { margin: 1em 0; } figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }\n"
         "figcaption { font-size: 0.9em; color: #555; }\n"
         "table { border-collapse: collapse; } td, th { padding: 0.2em 0.8em; border-bottom: 1px solid #eee; "
         "text-align: left; }\n"
         "code { font-size: 0.95em; } .bad { color: #b00; font-weight: bold; } .good { color: #070; }\n"
         "</style>\n</head>\n";
}

std::string Fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

std::string LinkedFigureHtml(const std::string& src, const std::string& alt, const std::string& caption) {
  return "<figure><a href=\"" + HtmlEscape(src) + "\"><img src=\"" + HtmlEscape(src) + "\" alt=\"" +
         HtmlEscape(alt) + "\"></a><figcaption>" + caption + "</figcaption></figure>\n";
}

std::string FlickerFigureHtml(const std::string& first, const std::string& second,
                              const std::string& alt, const std::string& caption) {
  return "<figure class=\"flicker\"><div class=\"flick\"><img src=\"" + HtmlEscape(first) +
         "\" alt=\"" + HtmlEscape(alt) + " (first)\"><img class=\"second\" src=\"" +
         HtmlEscape(second) + "\" alt=\"" + HtmlEscape(alt) + " (second)\"></div><figcaption>" +
         caption + "</figcaption></figure>\n";
}

const char* PairAndFlickerCss() {
  return ".grid2 { display: grid; grid-template-columns: repeat(2, minmax(0, 1fr)); gap: 0.8em; }\n"
         "@media (max-width: 900px) { .grid2 { grid-template-columns: minmax(0, 1fr); } }\n"
         ".grid2 figure { margin: 0; }\n"
         ".flick { position: relative; line-height: 0; }\n"
         ".flick img { width: 100%; height: auto; border: 1px solid #ddd; }\n"
         ".flick img.second { position: absolute; left: 0; top: 0; "
         "animation: flick 2.4s steps(1, end) infinite; }\n"
         ".flick:hover img.second { animation-play-state: paused; }\n"
         "@keyframes flick { 0% { opacity: 1; } 50% { opacity: 0; } }\n"
         "@media (prefers-reduced-motion: reduce) { .flick img.second { animation: none; } }\n";
}

}  // namespace roadcalib
