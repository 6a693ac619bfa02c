// `campelo survey serve`: the paper's questionnaire (§4) run in a browser. A subject enters an id,
// then sees one pair at a time — the render crop beside the drawing crop, what to judge in plain
// words, a 0–10 scale of buttons (mouse, Tab and Enter, or the digit keys) — in an order of
// their own, with their progress; the link they are given resumes where they stopped. Every vote
// is committed (survey/study_db.h) before the next page is served.
//
// The study folder: questions.csv (the format `survey report` reads: question, characteristic,
// scope, render, drawing, expected, text; kind, condition_a, condition_b for forced-choice
// questions) and pairs/q<N>_render.png, pairs/q<N>_drawing.png for every rating question,
// pairs/q<N>_a.png, pairs/q<N>_b.png for every choice question ("which of the two …?", answered
// by choosing one image). Each subject sees each pair's two images on sides counterbalanced
// across subjects (study_order.h), and the export records the side. Requests are checked: a vote is
// an integer on the scale, a subject id from [A-Za-z0-9_-], a token that is that subject's, images
// only by their exact names in the study, bodies at most 8 kB. Binds to 127.0.0.1 unless told
// otherwise.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "survey/study_fields.h"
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
  // A study takes at most this many subjects (then 503), and one address may start at most
  // `starts_per_minute` of them (then 429): no client can fill the report with subjects or try
  // participant codes by the thousand.
  int max_subjects = 1000;
  int starts_per_minute = 120;
  // Worker threads: each open connection holds one while it is read (cpp-httplib's default of
  // 8 let 8 slow clients stop the study).
  int threads = 64;
  // A connection is closed this many seconds after it opened, whatever it is doing: a client
  // dripping a header line every few seconds holds a worker no longer (survey/
  // connection_deadline.h). Browsers reopen one as needed; keep-alive lasts 2 s of quiet.
  double connection_seconds = 60;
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
  std::vector<StudyField> fields;  // asked of each subject on the start page (texts.json)
  // SHA-256 over questions.csv and every pair image: the votes database is bound to it, so votes
  // are never mixed across two versions of a study's pairs.
  std::string fingerprint;
};
// The study folder checked: questions.csv read, every pair image present. InputError naming the
// missing file otherwise.
StudyDefinition LoadStudyFolder(const std::string& dir);

// Serves until the process is stopped. ready(url, admin_token) is called once listening.
void ServeStudy(const StudyServerOptions& options,
                const std::function<void(const std::string&, const std::string&)>& ready);

// `campelo survey export`: the database's votes as the wide CSV survey report reads; the study's
// rating questions give the columns (every one, answered or not), else the questions voted on.
std::string ExportStudyVotes(const std::string& db_path, const std::string& study_dir);
// The tidy long CSV: one row per vote with subject, question, kind, vote (rating) or choice (a
// or b), the image on the left (render, drawing, a or b), its position in the subject's order,
// when they started and answered (UTC), the milliseconds they took over the pair (since their
// previous vote or their start; blank where not kept), the study's scale and the consent time.
// `survey report` reads its ratings as a long layout, `survey choice` its choices.
std::string ExportStudyVotesLong(const std::string& db_path, const std::string& study_dir);
// One row per subject: subject, started, consent_ms, votes, and a column per field the study
// asks (study_fields.h). Text a spreadsheet would run as a formula is quoted with a '.
std::string ExportStudySubjects(const std::string& db_path, const std::string& study_dir);

}  // namespace campelo
