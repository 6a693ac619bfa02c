#include "survey/study_fields.h"

#include <algorithm>
#include <set>

#include "core/error.h"
#include "core/format.h"
#include "core/parse.h"
#include "core/utf8.h"

namespace campelo {
namespace {

bool IsFieldName(const std::string& name) {
  return !name.empty() && name.size() <= 40 && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

// Code points, for a limit a subject can read ("at most 200 characters").
size_t Characters(const std::string& text) {
  return size_t(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

}  // namespace

std::vector<StudyField> ReadStudyFields(JsonReader& reader, const char* key) {
  std::vector<StudyField> fields;
  std::set<std::string> names;
  for (JsonReader f : reader.Objects(key, false)) {
    StudyField field;
    field.name = f.String("name");
    if (!IsFieldName(field.name))
      f.Fail("name", "'" + field.name + "' is not 1–40 of a-z, 0-9 and '_'");
    // The subjects export has these columns already.
    if (field.name == "subject" || field.name == "started" || field.name == "consent_ms" ||
        field.name == "votes" || !names.insert(field.name).second)
      f.Fail("name", "'" + field.name +
                         "' is taken (subject, started, consent_ms, votes, or "
                         "another field)");
    field.label = f.String("label");
    if (field.label.size() > 2000) f.Fail("label", "is over 2,000 characters");
    f.ReadChoice("type", &field.type, {"text", "number", "choice"});
    f.Read("required", &field.required);
    if (field.type == "number") {
      f.Read("min", &field.min, -1e9, 1e9);
      f.Read("max", &field.max, -1e9, 1e9);
      if (field.max < field.min) f.Fail("max", "lies below min");
    }
    if (field.type == "choice") {
      field.options = f.Strings("options");
      if (field.options.size() > 100) f.Fail("options", "lists over 100 options");
      for (const std::string& o : field.options)
        if (o.size() > 200) f.Fail("options", "has an option over 200 characters");
    }
    if (field.type == "text") f.Read("max_length", &field.max_length, 1, 10000);
    f.Finish();
    fields.push_back(std::move(field));
  }
  if (fields.size() > 50) reader.Fail(key, "asks over 50 questions");
  return fields;
}

nlohmann::json StudyFieldsToJson(const std::vector<StudyField>& fields) {
  nlohmann::json out = nlohmann::json::array();
  for (const StudyField& f : fields) {
    nlohmann::json j = {
        {"name", f.name}, {"label", f.label}, {"type", f.type}, {"required", f.required}};
    if (f.type == "number") j["min"] = f.min, j["max"] = f.max;
    if (f.type == "choice") j["options"] = f.options;
    if (f.type == "text") j["max_length"] = f.max_length;
    out.push_back(j);
  }
  return out;
}

nlohmann::json CheckFieldAnswers(const std::vector<StudyField>& fields,
                                 const std::map<std::string, std::string>& answers) {
  nlohmann::json kept = nlohmann::json::object();
  for (const StudyField& f : fields) {
    const auto it = answers.find(f.name);
    const std::string value = it == answers.end() ? "" : Trimmed(it->second);
    const std::string what = "'" + f.label + "'";
    if (value.empty()) {
      if (f.required) throw InputError(what + " needs an answer");
      continue;
    }
    if (FirstInvalidUtf8(value) != std::string::npos)
      throw InputError(what + ": the answer is not readable text");
    if (f.type == "number") {
      kept[f.name] = ParseNumber(what, value, f.min, f.max);
    } else if (f.type == "choice") {
      if (std::find(f.options.begin(), f.options.end(), value) == f.options.end())
        throw InputError(what + ": choose one of the answers offered");
      kept[f.name] = value;
    } else {
      if (Characters(value) > size_t(f.max_length))
        throw InputError(what + ": at most " + std::to_string(f.max_length) + " characters");
      if (std::any_of(value.begin(), value.end(),
                      [](char c) { return static_cast<unsigned char>(c) < 0x20; }))
        throw InputError(what + ": one line of text, please");
      kept[f.name] = value;
    }
  }
  return kept;
}

}  // namespace campelo
