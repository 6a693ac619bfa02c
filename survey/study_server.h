// `campelo survey serve`: the paper's questionnaire (§4) run in a browser. A subject enters an id,
// then sees one pair at a time — the render crop beside the drawing crop, what to judge in plain
// words, a 0–10 scale of buttons (mouse, Tab and Enter, or the digit keys) — in an order of
// their own, with their progress; the link they are given resumes where they stopped. Every vote
// is committed (survey/study_db.h) before the next page is served.
//
// The study folder: questions.csv (the format `survey report` reads: question, characteristic,
// scope, render, drawing, expected, text) and pairs/q<N>_render.png, pairs/q<N>_drawing.png for
// every question. Requests are checked: a vote is an integer on the scale, a subject id from
// [A-Za-z0-9_-], a token that is that subject's, images only by their exact names in the study,
// bodies at most 16 kB. Binds to 127.0.0.1 unless told otherwise.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "survey/survey_data.h"

namespace campelo {

struct StudyServerOptions {
  std::string study_dir;
  std::string db_path;
  std::string host = "127.0.0.1";
  int port = 8080;          // 0: any free port (the ready callback says which)
  std::string admin_token;  // empty: a random one, reported by the ready callback
  int scale_lo = 0, scale_hi = 10;
  // A control is shown at least this many other questions away from the pair it repeats
  // (lowered for a study too small to allow it).
  int control_gap = 3;
  bool IsValid(std::string* why) const;
};

struct StudyDefinition {
  std::vector<QuestionInfo> questions;  // by question number
  std::vector<int> numbers;
  // The scale questions.csv declares (`study build` writes the study file's); none: the
  // server's options (the paper's 0..10).
  std::optional<VoteScale> scale;
  std::string low_label = "not alike at all", high_label = "alike in every way";
  // The researcher's words (texts.json, written by `study build`; empty: the defaults): the
  // start page's introduction, instructions above every pair, a consent text the subject must
  // agree to before any question (none: no consent page), and the closing page's thanks.
  std::string intro, instructions, consent, thanks;
};
// The study folder checked: questions.csv read, every pair image present. InputError naming the
// missing file otherwise.
StudyDefinition LoadStudyFolder(const std::string& dir);

// Serves until the process is stopped. ready(url, admin_token) is called once listening.
void ServeStudy(const StudyServerOptions& options,
                const std::function<void(const std::string&, const std::string&)>& ready);

// `campelo survey export`: the database's votes as the wide CSV survey report reads; the study's
// questions give the columns (every question, answered or not), else the questions voted on.
std::string ExportStudyVotes(const std::string& db_path, const std::string& study_dir);
// The tidy long CSV: one row per vote with subject, question, vote, its position in the
// subject's order, when they started and answered (UTC), the milliseconds they took over the pair
// (since their previous vote or their start; blank where not kept) and the study's scale.
// `survey report` reads it as a long layout.
std::string ExportStudyVotesLong(const std::string& db_path, const std::string& study_dir);

}  // namespace campelo
