#include "core/json_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/file_util.h"
#include "core/format.h"

namespace campelo {
namespace {

using nlohmann::json;

// A value as the message quotes it, cut short when long.
std::string Quote(const json& value) {
  std::string s = value.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

// Line and column of a byte offset, 1-based.
std::string LineColumn(const std::string& text, size_t byte) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n')
      ++line, column = 1;
    else
      ++column;
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// How deep arrays and objects nest, found without recursion (strings skipped), and where the
// nesting first passes `limit`.
size_t NestingPastLimit(const std::string& text, int limit) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    if (c == '[' || c == '{') {
      if (++depth > limit) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string::npos;
}

}  // namespace

json ParseJson(const std::string& text, const std::string& source) {
  // No campelo file nests deeper than a few levels; 100,000 levels crashed nlohmann's
  // recursive dump (called for messages) and cost memory for nothing.
  constexpr int kMaxJsonDepth = 256;
  const size_t deep = NestingPastLimit(text, kMaxJsonDepth);
  if (deep != std::string::npos)
    throw FileError(source, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                                " levels at " + LineColumn(text, deep));
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    const size_t byte = e.byte > 0 ? e.byte - 1 : 0;
    std::string what = e.what();
    const size_t cut = what.find(": syntax error");
    if (cut != std::string::npos) what = what.substr(cut + 2);
    throw FileError(source, "not valid JSON at " + LineColumn(text, byte) + ": " + what);
  } catch (const json::exception& e) {
    // A number too large for a double ("1e999999") is out_of_range, not parse_error.
    std::string what = e.what();
    const size_t cut = what.find("] ");
    if (cut != std::string::npos) what = what.substr(cut + 2);
    throw FileError(source, "not valid JSON: " + what);
  }
}

json ReadJsonFile(const std::string& path) { return ParseJson(ReadWholeFile(path), path); }

JsonReader::JsonReader(const json& value, std::string source, std::string path, std::string noun)
    : object_(&value), source_(std::move(source)), path_(std::move(path)), noun_(std::move(noun)) {
  if (!value.is_object()) {
    if (path_.empty()) throw FileError(source_, "must be a JSON object, not " + Quote(value));
    throw FileError(source_, noun_ + " '" + path_ + "' must be an object, not " + Quote(value));
  }
}

std::string JsonReader::Where(const char* key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void JsonReader::Fail(const char* key, const std::string& why) const {
  throw FileError(source_, noun_ + " '" + Where(key) + "' " + why);
}

void JsonReader::FailHere(const std::string& why) const {
  if (path_.empty()) throw FileError(source_, why);
  throw FileError(source_, noun_ + " '" + path_ + "' " + why);
}

bool JsonReader::Has(const char* key) const { return object_->contains(key); }

bool JsonReader::IsNumber(const char* key) const {
  const auto it = object_->find(key);
  return it != object_->end() && it->is_number();
}

bool JsonReader::IsString(const char* key) const {
  const auto it = object_->find(key);
  return it != object_->end() && it->is_string();
}

void JsonReader::Skip(const char* key) { read_.insert(key); }

const json* JsonReader::Find(const char* key) {
  read_.insert(key);
  auto it = object_->find(key);
  return it == object_->end() ? nullptr : &*it;
}

const json& JsonReader::Require(const char* key) {
  const json* v = Find(key);
  if (!v) Fail(key, "is missing");
  return *v;
}

bool JsonReader::Read(const char* key, double* value, double lo, double hi) {
  const json* v = Find(key);
  if (!v) return false;
  if (!v->is_number()) Fail(key, "must be a number, not " + Quote(*v));
  const double d = v->get<double>();
  if (!std::isfinite(d) || d < lo || d > hi)
    Fail(key, "is " + Quote(*v) + ", outside [" + ShortestDecimal(lo) + ", " + ShortestDecimal(hi) +
                  "]");
  *value = d;
  return true;
}

bool JsonReader::Read(const char* key, float* value, float lo, float hi) {
  double d = 0;
  if (!Read(key, &d, std::numeric_limits<double>::lowest(), std::numeric_limits<double>::max()))
    return false;
  // Checked as the float it is stored as: a bound like 0.1f is written "0.1", which as a double
  // lies just below the bound.
  const float f = float(d);
  if (!std::isfinite(f) || f < lo || f > hi)
    Fail(key, "is " + Quote(*Find(key)) + ", outside [" + ShortestDecimal(lo) + ", " +
                  ShortestDecimal(hi) + "]");
  *value = f;
  return true;
}

bool JsonReader::Read(const char* key, int* value, int lo, int hi) {
  const json* v = Find(key);
  if (!v) return false;
  if (!v->is_number_integer()) Fail(key, "must be an integer, not " + Quote(*v));
  // Unsigned values above the signed range compare as huge, not as wrapped negatives.
  const bool huge = v->is_number_unsigned() && v->get<unsigned long long>() > (1ull << 62);
  const long long i = huge ? (1ll << 62) : v->get<long long>();
  if (i < lo || i > hi)
    Fail(key,
         "is " + Quote(*v) + ", outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  *value = int(i);
  return true;
}

bool JsonReader::Read(const char* key, bool* value) {
  const json* v = Find(key);
  if (!v) return false;
  if (!v->is_boolean()) Fail(key, "must be true or false, not " + Quote(*v));
  *value = v->get<bool>();
  return true;
}

bool JsonReader::Read(const char* key, std::string* value) {
  const json* v = Find(key);
  if (!v) return false;
  if (!v->is_string()) Fail(key, "must be a string, not " + Quote(*v));
  *value = v->get<std::string>();
  return true;
}

bool JsonReader::Read(const char* key, glm::vec3* value, float lo, float hi) {
  const json* v = Find(key);
  if (!v) return false;
  if (!v->is_array() || v->size() != 3) Fail(key, "must be an array of three numbers");
  glm::vec3 out;
  for (int k = 0; k < 3; ++k) {
    if (!(*v)[k].is_number()) Fail(key, "must be an array of three numbers");
    const double d = (*v)[k].get<double>();
    if (!std::isfinite(d) || d < lo || d > hi)
      Fail(key,
           "has a component outside [" + ShortestDecimal(lo) + ", " + ShortestDecimal(hi) + "]");
    out[k] = float(d);
  }
  *value = out;
  return true;
}

glm::dvec2 JsonReader::PointOf(const json& v, const std::string& where) const {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    throw FileError(source_, noun_ + " '" + where + "' must be [x, y], not " + Quote(v));
  const glm::dvec2 p(v[0].get<double>(), v[1].get<double>());
  if (!std::isfinite(p.x) || !std::isfinite(p.y))
    throw FileError(source_, noun_ + " '" + where + "' has a non-finite coordinate");
  return p;
}

bool JsonReader::ReadPoint(const char* key, glm::dvec2* value) {
  const json* v = Find(key);
  if (!v) return false;
  *value = PointOf(*v, Where(key));
  return true;
}

bool JsonReader::ReadChoice(const char* key, std::string* value,
                            std::initializer_list<const char*> choices) {
  const json* v = Find(key);
  if (!v) return false;
  std::string list;
  for (const char* c : choices) list += std::string(list.empty() ? "" : ", ") + "\"" + c + "\"";
  if (v->is_string()) {
    const std::string s = v->get<std::string>();
    for (const char* c : choices) {
      if (s == c) {
        *value = s;
        return true;
      }
    }
  }
  Fail(key, "must be one of " + list + ", not " + Quote(*v));
}

double JsonReader::Number(const char* key, double lo, double hi) {
  Require(key);
  double d = 0;
  Read(key, &d, lo, hi);
  return d;
}

int JsonReader::Integer(const char* key, int lo, int hi) {
  Require(key);
  int i = 0;
  Read(key, &i, lo, hi);
  return i;
}

std::string JsonReader::String(const char* key) {
  Require(key);
  std::string s;
  Read(key, &s);
  return s;
}

glm::dvec2 JsonReader::Point(const char* key) { return PointOf(Require(key), Where(key)); }

bool JsonReader::ReadSize(const char* key, int lo, int hi, int* width, int* height) {
  if (!Has(key)) return false;
  if (IsNumber(key)) {
    *width = *height = Integer(key, lo, hi);
    return true;
  }
  const std::vector<double> size = Numbers(key, 2);
  for (double v : size)
    if (!(v >= lo && v <= hi && v == std::floor(v)))
      Fail(key, "must be whole pixels, " + std::to_string(lo) + ".." + std::to_string(hi));
  *width = int(size[0]), *height = int(size[1]);
  return true;
}

std::vector<double> JsonReader::Numbers(const char* key, size_t count) {
  const json& v = Require(key);
  const std::string shape =
      count ? "an array of " + std::to_string(count) + " numbers" : "a non-empty array of numbers";
  if (!v.is_array() || v.empty() || (count && v.size() != count)) Fail(key, "must be " + shape);
  std::vector<double> out;
  for (const json& x : v) {
    if (!x.is_number()) Fail(key, "must be " + shape + ", not " + Quote(v));
    const double d = x.get<double>();
    if (!std::isfinite(d)) Fail(key, "has a non-finite number");
    out.push_back(d);
  }
  return out;
}

std::vector<std::string> JsonReader::Strings(const char* key) {
  const json& v = Require(key);
  if (!v.is_array() || v.empty()) Fail(key, "must be a non-empty array of strings");
  std::vector<std::string> out;
  for (const json& x : v) {
    if (!x.is_string() || x.get<std::string>().empty())
      Fail(key, "must be an array of non-empty strings, not " + Quote(v));
    if (std::find(out.begin(), out.end(), x.get<std::string>()) != out.end())
      Fail(key, "lists '" + x.get<std::string>() + "' twice");
    out.push_back(x.get<std::string>());
  }
  return out;
}

std::array<double, 4> JsonReader::Rect(const char* key) {
  const std::vector<double> q = Numbers(key, 4);
  if (q[2] <= 0 || q[3] <= 0) Fail(key, "is empty (w and h must be positive)");
  return {q[0], q[1], q[2], q[3]};
}

std::vector<glm::dvec2> JsonReader::Points(const char* key, size_t min_count) {
  const json& v = Require(key);
  if (!v.is_array()) Fail(key, "must be an array of [x, y] points");
  if (v.size() < min_count)
    Fail(key, "needs " + std::to_string(min_count) + " points or more (has " +
                  std::to_string(v.size()) + ")");
  std::vector<glm::dvec2> out;
  for (size_t i = 0; i < v.size(); ++i)
    out.push_back(PointOf(v[i], Where(key) + "[" + std::to_string(i) + "]"));
  return out;
}

JsonReader JsonReader::Object(const char* key) {
  static const json kEmpty = json::object();
  const json* v = Find(key);
  return JsonReader(v ? *v : kEmpty, source_, Where(key), noun_);
}

std::vector<JsonReader> JsonReader::Objects(const char* key, bool required) {
  const json* v = required ? &Require(key) : Find(key);
  std::vector<JsonReader> out;
  if (!v) return out;
  if (!v->is_array()) Fail(key, "must be an array, not " + Quote(*v));
  for (size_t i = 0; i < v->size(); ++i)
    out.emplace_back((*v)[i], source_, Where(key) + "[" + std::to_string(i) + "]", noun_);
  return out;
}

void JsonReader::Finish() const {
  for (auto it = object_->begin(); it != object_->end(); ++it) {
    if (!read_.count(it.key()))
      throw FileError(source_, "unknown " + noun_ + " '" + Where(it.key().c_str()) + "'");
  }
}

std::vector<glm::dvec2> ReadRectOrPolygon(JsonReader* object) {
  const bool rect = object->Has("rect"), polygon = object->Has("polygon");
  if (rect && polygon) object->Fail("rect", "and 'polygon' cannot both be given");
  if (rect) {
    const std::array<double, 4> q = object->Rect("rect");
    return {{q[0], q[1]}, {q[0] + q[2], q[1]}, {q[0] + q[2], q[1] + q[3]}, {q[0], q[1] + q[3]}};
  }
  if (polygon) return object->Points("polygon", 3);
  return {};
}

}  // namespace campelo
