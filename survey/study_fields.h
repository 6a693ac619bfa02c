// Questions a study asks its subjects about themselves (age, training in drawing, how they see):
// the optional demographics of a perceptual study, declared in the study file, shown on the
// start page, checked on the server and kept beside the subject (paper §4 reports its subjects'
// background in prose; a study of one's own records it per subject).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/json_reader.h"

namespace campelo {

struct StudyField {
  std::string name;           // [a-z0-9_], 1–40: the column of the subjects export
  std::string label;          // what the page asks, shown escaped
  std::string type = "text";  // "text" | "number" | "choice"
  bool required = false;
  double min = -1e9, max = 1e9;      // number: the range accepted
  std::vector<std::string> options;  // choice: one of these
  int max_length = 200;              // text: at most this many characters
};

// `demographics`: an array of {name, label, type, required, min, max, options, max_length};
// every key checked (JsonReader's messages name the file and dotted key). Empty when absent.
std::vector<StudyField> ReadStudyFields(JsonReader& reader, const char* key);
nlohmann::json StudyFieldsToJson(const std::vector<StudyField>& fields);

// A subject's answers (form value by field name) checked against the fields: the JSON object
// kept in the database (numbers as numbers; blank optional answers left out). InputError saying
// which field and why otherwise, in words for the subject.
nlohmann::json CheckFieldAnswers(const std::vector<StudyField>& fields,
                                 const std::map<std::string, std::string>& answers);

}  // namespace campelo
