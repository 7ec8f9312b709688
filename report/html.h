// Small helpers for the HTML pages roadcalib writes: escaping and a shared style sheet. Pages
// are self-contained and work offline from their folder (relative links only).
#pragma once

#include <string>


namespace roadcalib {

// Escapes &, <, >, " and ' for use in HTML text and attribute values.
std::string HtmlEscape(const std::string& text);

// The <head> of a page with the given title: charset, viewport and the inline style sheet.
std::string HtmlHead(const std::string& title);

// A number with a fixed count of decimals, for the pages' tables and sentences.
std::string Fixed(double value, int decimals);

// A figure whose picture opens at full size when clicked: <figure><a><img></a><figcaption>.
// `caption` is HTML.
std::string LinkedFigureHtml(const std::string& src, const std::string& alt, const std::string& caption);

// Two pictures of one size in one place, the second shown and hidden in turn (a flicker: what
// moved between them stands out); held still under the pointer, still for a reader who asked for
// less motion. Needs FlickerCss() in the page's style.
std::string FlickerFigureHtml(const std::string& first, const std::string& second,
                              const std::string& alt, const std::string& caption);
// The rules for FlickerFigureHtml and for .grid2 (pairs side by side, one column under 900 px).
const char* PairAndFlickerCss();

}  // namespace roadcalib
