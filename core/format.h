// Numbers as text for reports and messages: fixed digits for tables, and the shortest decimal
// that reads back to the same float (so a style written and re-read is bit-identical and shows
// 0.3, not 0.30000001192092896).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace campelo {

// printf("%.*f"); "nan"/"inf" for non-finite values.
std::string FormatFixed(double value, int digits);
// Shortest round-trip decimal of a float (std::to_chars).
std::string ShortestDecimal(float value);
std::string ShortestDecimal(double value);

// Text for one cell of a Markdown table: '|' escaped, line breaks as spaces, so a name from a
// user's file (a subject "a|b") cannot split or end the table.
std::string MarkdownCell(const std::string& text);

// A JSON result for a person to read on a terminal: one "key: value" per line, nested objects
// indented, numbers to `significant` digits, short arrays of numbers inline, longer arrays
// shortened to their first items and a count. (--json prints the exact JSON.)
std::string JsonAsText(const nlohmann::json& value, int significant = 4);

}  // namespace campelo
