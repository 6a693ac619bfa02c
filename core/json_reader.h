// One strict reader for every JSON input — styles, guides, regions, pairs, report folders —
// the `Section` idea of the style reader generalised (pbrt-v4's "unused parameter" check):
// values are typed and ranged, a key the reader never asked for is an error, and every message
// names the file and the dotted key ("guides.json: key 'guides[2].shadow' must be [x, y]").
// All failures are InputError (exit 2).
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace campelo {

// Parses a whole file; a syntax error names the file, the line and the column.
nlohmann::json ReadJsonFile(const std::string& path);
nlohmann::json ParseJson(const std::string& text, const std::string& source);

class JsonReader {
 public:
  // `value` must be an object and must outlive the reader. source: the file (or what stands
  // for it); path: the dotted position of `value` ("" at the top); noun: how messages call a
  // key ("key", "style key").
  JsonReader(const nlohmann::json& value, std::string source, std::string path = "",
             std::string noun = "key");

  bool Has(const char* key) const;       // does not count as reading it
  bool IsNumber(const char* key) const;  // present and a number (a key of two forms)
  bool IsString(const char* key) const;  // present and a string
  void Skip(const char* key);            // accepted and ignored ("$schema", "comment")

  // Optional values: false and *value untouched when the key is absent.
  bool Read(const char* key, double* value, double lo, double hi);
  bool Read(const char* key, float* value, float lo, float hi);
  bool Read(const char* key, int* value, int lo, int hi);
  bool Read(const char* key, bool* value);
  bool Read(const char* key, std::string* value);
  bool Read(const char* key, glm::vec3* value, float lo, float hi);  // [x, y, z]
  bool ReadPoint(const char* key, glm::dvec2* value);                // [x, y], finite
  // A picture size: N (square) or [W, H], whole pixels in [lo, hi]; *width, *height untouched
  // when the key is absent.
  bool ReadSize(const char* key, int lo, int hi, int* width, int* height);
  // One of `choices`; the message lists them.
  bool ReadChoice(const char* key, std::string* value, std::initializer_list<const char*> choices);

  // Required values: a missing key is an error naming it.
  double Number(const char* key, double lo, double hi);
  int Integer(const char* key, int lo, int hi);
  std::string String(const char* key);
  glm::dvec2 Point(const char* key);
  // An array of numbers of this length (0: any length ≥ 1), each finite.
  std::vector<double> Numbers(const char* key, size_t count);
  // A non-empty array of non-empty, distinct strings.
  std::vector<std::string> Strings(const char* key);
  // [x, y, w, h] with w and h positive (pixels).
  std::array<double, 4> Rect(const char* key);
  // An array of [x, y] points, at least min_count of them.
  std::vector<glm::dvec2> Points(const char* key, size_t min_count);

  // Nested objects: an absent key gives an empty object (every optional key then absent).
  JsonReader Object(const char* key);
  // An array of objects; absent → empty unless `required`.
  std::vector<JsonReader> Objects(const char* key, bool required);

  // Throws for the first key that no call above asked for.
  void Finish() const;

  // Messages about this object's keys, for checks the reader cannot express.
  [[noreturn]] void Fail(const char* key, const std::string& why) const;
  [[noreturn]] void FailHere(const std::string& why) const;
  std::string Where(const char* key) const;  // the dotted key
  const std::string& source() const { return source_; }

 private:
  const nlohmann::json* Find(const char* key);
  const nlohmann::json& Require(const char* key);
  glm::dvec2 PointOf(const nlohmann::json& value, const std::string& where) const;

  const nlohmann::json* object_;
  std::string source_, path_, noun_;
  std::set<std::string> read_;
};

// The image-region convention of regions and pairs files: "rect": [x, y, w, h] (pixels, y down,
// w and h > 0) or "polygon": [[x, y], …] (3 points or more). Returns the rect's four corners or
// the polygon; empty when neither key is there. Fails when both are.
std::vector<glm::dvec2> ReadRectOrPolygon(JsonReader* object);

}  // namespace campelo
