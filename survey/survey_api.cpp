// The public ReadSurvey and AnalyzeSurvey (include/campelo/survey.h) over the readers of
// survey/survey_data.h and the analysis of survey/survey_report.h.
#include <campelo/survey.h>

#include <set>

#include "core/error.h"
#include "survey/survey_data.h"
#include "survey/survey_report.h"

namespace campelo {
namespace {

// The checks the file readers apply, for tables built in code: a vote table the analysis can
// index without looking, and one question's metadata per vote column.
void CheckRequest(const SurveyRequest& r) {
  const VoteTable& v = r.votes;
  const std::string what = v.path.empty() ? std::string("votes") : v.path;
  if (v.scale.lo >= v.scale.hi)
    throw InputError(what + ": the scale " + v.scale.Text() + " is empty (lo must be below hi)");
  if (v.subjects.empty() || v.questions.empty())
    throw InputError(what + ": no subjects or no questions");
  if (v.votes.size() != v.subjects.size())
    throw InputError(what + ": " + std::to_string(v.votes.size()) + " vote rows for " +
                     std::to_string(v.subjects.size()) + " subjects");
  std::set<std::string> subjects(v.subjects.begin(), v.subjects.end());
  if (subjects.size() != v.subjects.size()) throw InputError(what + ": a subject is repeated");
  std::set<int> questions(v.questions.begin(), v.questions.end());
  if (questions.size() != v.questions.size()) throw InputError(what + ": a question is repeated");
  for (size_t s = 0; s < v.votes.size(); ++s) {
    if (v.votes[s].size() != v.questions.size())
      throw InputError(what + ": subject " + v.subjects[s] + " has " +
                       std::to_string(v.votes[s].size()) + " votes for " +
                       std::to_string(v.questions.size()) + " questions");
    for (size_t q = 0; q < v.questions.size(); ++q)
      if (v.votes[s][q] && (*v.votes[s][q] < v.scale.lo || *v.votes[s][q] > v.scale.hi))
        throw InputError(what + ": subject " + v.subjects[s] + ", question " +
                         std::to_string(v.questions[q]) + ": vote " +
                         std::to_string(*v.votes[s][q]) + " is outside " + v.scale.Text());
  }
  if (!r.questions.empty()) {
    if (r.questions.size() != v.questions.size())
      throw InputError(what + ": " + std::to_string(r.questions.size()) +
                       " questions described for " + std::to_string(v.questions.size()) + " voted");
    for (size_t q = 0; q < v.questions.size(); ++q)
      if (r.questions[q].question != v.questions[q])
        throw InputError(what + ": question " + std::to_string(v.questions[q]) +
                         " is described as question " + std::to_string(r.questions[q].question));
  }
}

}  // namespace

SurveyRequest ReadSurvey(const std::string& votes_path, const std::string& questions_path,
                         const std::optional<VoteScale>& scale) {
  const std::map<int, QuestionInfo> table =
      questions_path.empty() ? std::map<int, QuestionInfo>{} : LoadQuestionTable(questions_path);
  VoteReadOptions read;
  read.scale = scale.value_or(VoteScale{});
  read.scale_assumed = !scale;
  for (const auto& [q, info] : table) read.question_texts[q] = info.text;
  SurveyRequest request;
  request.votes = LoadVotes(votes_path, read);
  request.questions = QuestionsFor(table, questions_path, request.votes);
  return request;
}

nlohmann::json AnalyzeSurvey(const SurveyRequest& request) {
  SurveyOptions options;
  options.read.scale = request.votes.scale;
  const auto [low, high] = DefaultThresholds(request.votes.scale);
  options.low = request.low.value_or(low), options.high = request.high.value_or(high);
  options.bootstrap_resamples = request.bootstrap_resamples, options.seed = request.seed;
  options.control_pair = request.control_pair;
  std::string why;
  if (!options.IsValid(&why, /*need_paths=*/false)) throw InputError(why);
  CheckRequest(request);
  SurveyInputs inputs;
  inputs.votes = request.votes;
  inputs.questions = request.questions;
  if (inputs.questions.empty())
    for (int q : request.votes.questions) {
      QuestionInfo info;
      info.question = q;
      inputs.questions.push_back(info);
    }
  return ReportToJson(AnalyzeSurvey(inputs, options));
}

}  // namespace campelo
