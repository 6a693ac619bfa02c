// The questions a study asks its subjects about themselves (survey/study_fields.h): the study
// file's declarations are checked key by key, and a subject's answers are kept only when they
// fit (a number in range, one of the options, one line of text), required ones present.
#include "survey/study_fields.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace campelo {
namespace {

std::vector<StudyField> Fields(const char* text) {
  const nlohmann::json doc = nlohmann::json::parse(text);
  JsonReader r(doc, "study.json");
  std::vector<StudyField> fields = ReadStudyFields(r, "demographics");
  r.Finish();
  return fields;
}

std::string Refusal(const char* text) {
  try {
    Fields(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(StudyFields, DeclarationsAreCheckedKeyByKey) {
  const auto fields = Fields(R"({"demographics": [
      {"name": "age", "label": "Your age", "type": "number", "min": 16, "max": 110, "required": true},
      {"name": "training", "label": "Training", "type": "choice", "options": ["none", "some"]},
      {"name": "note", "label": "Anything else?", "max_length": 80}]})");
  ASSERT_EQ(fields.size(), 3u);
  EXPECT_EQ(fields[0].type, "number");
  EXPECT_TRUE(fields[0].required);
  EXPECT_EQ(fields[1].options, (std::vector<std::string>{"none", "some"}));
  EXPECT_EQ(fields[2].type, "text");
  EXPECT_EQ(fields[2].max_length, 80);
  EXPECT_TRUE(Fields("{}").empty());

  EXPECT_NE(
      Refusal(R"({"demographics": [{"name": "Age!", "label": "x"}]})").find("demographics[0].name"),
      std::string::npos);
  EXPECT_NE(Refusal(R"({"demographics": [{"name": "votes", "label": "x"}]})").find("taken"),
            std::string::npos);
  EXPECT_NE(
      Refusal(R"({"demographics": [{"name": "a", "label": "x"}, {"name": "a", "label": "y"}]})")
          .find("taken"),
      std::string::npos);
  EXPECT_NE(Refusal(R"({"demographics": [{"name": "a", "label": "x", "type": "choice"}]})")
                .find("options"),
            std::string::npos);
  EXPECT_NE(Refusal(R"({"demographics": [{"name": "a", "label": "x", "type": "choice",
                        "options": ["y", "y"]}]})")
                .find("twice"),
            std::string::npos);
  EXPECT_NE(Refusal(R"({"demographics": [{"name": "a", "label": "x", "type": "number",
                        "min": 5, "max": 1}]})")
                .find("below min"),
            std::string::npos);
  EXPECT_NE(
      Refusal(R"({"demographics": [{"name": "a", "label": "x", "colour": 1}]})").find("colour"),
      std::string::npos);
}

TEST(StudyFields, AnswersAreKeptOnlyWhenTheyFit) {
  const auto fields = Fields(R"({"demographics": [
      {"name": "age", "label": "Your age", "type": "number", "min": 16, "max": 110, "required": true},
      {"name": "training", "label": "Training", "type": "choice", "options": ["none", "some"]},
      {"name": "note", "label": "Anything else?", "max_length": 5}]})");
  const nlohmann::json kept =
      CheckFieldAnswers(fields, {{"age", " 34 "}, {"training", "some"}, {"note", ""}});
  EXPECT_EQ(kept, nlohmann::json::parse(R"({"age": 34.0, "training": "some"})"));
  // The five-character limit counts characters, not bytes.
  EXPECT_EQ(CheckFieldAnswers(fields, {{"age", "20"}, {"note", "ação!"}})["note"], "ação!");
  auto refused = [&](std::map<std::string, std::string> answers, const char* words) {
    try {
      CheckFieldAnswers(fields, answers);
    } catch (const InputError& e) {
      return std::string(e.what()).find(words) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(refused({}, "'Your age' needs an answer"));
  EXPECT_TRUE(refused({{"age", "12"}}, "outside"));
  EXPECT_TRUE(refused({{"age", "nan"}}, "not a finite number"));
  EXPECT_TRUE(refused({{"age", "1e400"}}, "not a finite number"));
  EXPECT_TRUE(refused({{"age", "30"}, {"training", "lots"}}, "choose one"));
  EXPECT_TRUE(refused({{"age", "30"}, {"note", "too long"}}, "at most 5"));
  EXPECT_TRUE(refused({{"age", "30"}, {"note", "a\nb"}}, "one line"));
  EXPECT_TRUE(refused({{"age", "30"}, {"note", "\xff"}}, "not readable"));
}

}  // namespace
}  // namespace campelo
