#include "core/parse.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/format.h"

namespace campelo {

std::string Trimmed(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

std::string Lowercase(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
namespace {

bool WholeDouble(const std::string& text, double* out) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, *out);
  return ec == std::errc() && ptr == end && std::isfinite(*out);
}

bool WholeInteger(const std::string& text, long long* out) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, *out);
  return ec == std::errc() && ptr == end;
}

}  // namespace

double ParseNumber(const std::string& what, const std::string& text, double lo, double hi) {
  double v = 0;
  if (!WholeDouble(text, &v)) throw InputError(what + ": '" + text + "' is not a finite number");
  if (v < lo || v > hi)
    throw InputError(what + ": " + text + " is outside [" + ShortestDecimal(lo) + ", " +
                     ShortestDecimal(hi) + "]");
  return v;
}

long long ParseInteger(const std::string& what, const std::string& text, long long lo,
                       long long hi) {
  long long v = 0;
  if (!WholeInteger(text, &v)) throw InputError(what + ": '" + text + "' is not an integer");
  if (v < lo || v > hi)
    throw InputError(what + ": " + text + " is outside [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return v;
}

std::vector<double> ParseNumberList(const std::string& what, const std::string& text,
                                    size_t count) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string part;
  bool ok = !text.empty() && text.back() != ',';
  while (ok && std::getline(in, part, ',')) {
    double v = 0;
    ok = WholeDouble(part, &v);
    values.push_back(v);
  }
  if (!ok || values.empty() || (count && values.size() != count)) {
    const std::string shape = count == 3   ? "x,y,z (three numbers)"
                              : count == 2 ? "A,B (two numbers)"
                              : count      ? std::to_string(count) + " comma-separated numbers"
                                           : "comma-separated numbers";
    throw InputError(what + ": '" + text + "' is not " + shape);
  }
  return values;
}

glm::vec3 ParseVec3(const std::string& what, const std::string& text) {
  const std::vector<double> v = ParseNumberList(what, text, 3);
  for (double x : v)
    if (std::abs(x) > 3.4e38) throw InputError(what + ": '" + text + "' does not fit a float");
  return {float(v[0]), float(v[1]), float(v[2])};
}

ImageSize ParseSize(const std::string& what, const std::string& text, int lo, int hi,
                    bool square_ok) {
  const size_t x = text.find('x');
  long long w = 0, h = 0;
  bool ok;
  if (x == std::string::npos)
    ok = square_ok && WholeInteger(text, &w) && (h = w, true);
  else
    ok = WholeInteger(text.substr(0, x), &w) && WholeInteger(text.substr(x + 1), &h);
  if (!ok) throw InputError(what + ": '" + text + "' is not WIDTHxHEIGHT (e.g. 1024x1024)");
  if (w < lo || h < lo || w > hi || h > hi)
    throw InputError(what + ": " + text + " must be between " + std::to_string(lo) + "x" +
                     std::to_string(lo) + " and " + std::to_string(hi) + "x" + std::to_string(hi));
  return {int(w), int(h)};
}

std::vector<std::string> SplitList(const std::string& what, const std::string& text) {
  std::vector<std::string> words;
  std::stringstream in(text);
  std::string word;
  while (std::getline(in, word, ',')) {
    const size_t a = word.find_first_not_of(" \t"), b = word.find_last_not_of(" \t");
    if (a == std::string::npos) throw InputError(what + ": '" + text + "' has an empty item");
    words.push_back(word.substr(a, b - a + 1));
  }
  if (words.empty() || text.back() == ',')
    throw InputError(what + ": '" + text + "' has an empty item");
  return words;
}

}  // namespace campelo
