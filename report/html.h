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

}  // namespace roadcalib
