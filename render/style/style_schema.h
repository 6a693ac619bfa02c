// The one table of style keys (paper §3.3–§3.6): for each key its dotted name, where it lives in
// `Style`, the range it accepts, the range a tuning slider sweeps, and its help text. Parsing and
// writing style files, `campelo style keys`, the tuner's sliders and calibrate's clamps all read
// this table, so a key's range is written once. Defaults are the in-class initialisers of
// render/style/style.h (the `campelo` preset); the table reads them from a default `Style`.
#pragma once

#include <campelo/style.h>

#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

namespace campelo {

enum class StyleKeyKind {
  kNumber,             // float in [lo, hi]
  kInteger,            // int in [lo, hi]
  kBool,               // true / false
  kColor,              // RGB, each component in [lo, hi]
  kDirection,          // 3-vector, components in [lo, hi], normalised on reading, never zero
  kShadingModel,       // "media" | "campelo" | "phong" | "toon" | "flat"
  kHeighteningMedium,  // "gouache" | "chalk"
};

using StyleField = std::variant<float*, int*, bool*, glm::vec3*, ShadingModel*, HeighteningMedium*>;

struct StyleKey {
  const char* key;  // "lines.width_px": section, dot, name
  StyleKeyKind kind;
  double lo, hi;                // accepted range (per component for colours and directions)
  double slider_lo, slider_hi;  // the tuner's trackbar; equal values: no slider
  const char* help;             // what it does, with units and direction
  StyleField (*field)(Style&);

  std::string Section() const;  // "lines"
  std::string Name() const;     // "width_px"
  bool HasSlider() const { return slider_hi > slider_lo; }
  bool IsScalar() const {
    return kind == StyleKeyKind::kNumber || kind == StyleKeyKind::kInteger ||
           kind == StyleKeyKind::kBool;
  }
};

// Every key, grouped by section in the order a style file lists them.
const std::vector<StyleKey>& StyleKeys();
// nullptr when there is no such key.
const StyleKey* FindStyleKey(const std::string& dotted_key);

// A scalar key's value (bool as 0/1).
double GetStyleScalar(const Style& style, const StyleKey& key);
// Sets a scalar key; InputError naming `source` and the key when out of range, or not an
// integer for an integer key.
void SetStyleScalar(Style* style, const StyleKey& key, double value, const std::string& source);
// The value brought into the key's range (calibrate/'s fitted values).
double ClampToStyleRange(const char* dotted_key, double value);

// `campelo style keys`: a Markdown table of key, kind, default (of `defaults`), range, help.
std::string StyleKeysTable(const Style& defaults);
// `campelo style schema`: the same table as a JSON Schema (draft 2020-12) of a style file, with
// the defaults of `defaults` (docs/schemas/style.schema.json is this, for the campelo preset).
nlohmann::json StyleJsonSchema(const Style& defaults);

}  // namespace campelo
