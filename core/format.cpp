#include "core/format.h"

#include <algorithm>
#include <charconv>
#include <cstdio>

namespace campelo {

std::string FormatFixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

std::string ShortestDecimal(float value) {
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, end);
}

std::string ShortestDecimal(double value) {
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, end);
}

namespace {

std::string Scalar(const nlohmann::json& v, int significant) {
  if (v.is_number_float()) {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.*g", significant, v.get<double>());
    return buffer;
  }
  if (v.is_string()) return v.get<std::string>();
  return v.dump();  // integers, booleans, null
}

bool AllScalars(const nlohmann::json& array) {
  for (const auto& item : array)
    if (item.is_structured()) return false;
  return true;
}

void AppendText(const nlohmann::json& value, int significant, int indent, std::string* out) {
  constexpr size_t kInlineItems = 8;
  const std::string pad(size_t(indent) * 2, ' ');
  for (auto it = value.begin(); it != value.end(); ++it) {
    const nlohmann::json& v = it.value();
    const std::string key = value.is_object() ? it.key() : "-";
    if (v.is_object() && !v.empty()) {
      *out += pad + key + ":\n";
      AppendText(v, significant, indent + 1, out);
    } else if (v.is_array() && AllScalars(v)) {
      std::string items;
      for (size_t i = 0; i < std::min(v.size(), kInlineItems); ++i)
        items += (i ? ", " : "") + Scalar(v[i], significant);
      if (v.size() > kInlineItems) items += ", … (" + std::to_string(v.size()) + " in all)";
      *out += pad + key + ": [" + items + "]\n";
    } else if (v.is_array()) {
      *out += pad + key + ": " + std::to_string(v.size()) + " items\n";
      AppendText(v, significant, indent + 1, out);
    } else {
      *out += pad + key + ": " + Scalar(v, significant) + "\n";
    }
  }
}

}  // namespace

std::string JsonAsText(const nlohmann::json& value, int significant) {
  std::string out;
  if (value.is_structured())
    AppendText(value, significant, 0, &out);
  else
    out = Scalar(value, significant) + "\n";
  return out;
}

std::string MarkdownCell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out;
}

}  // namespace campelo
