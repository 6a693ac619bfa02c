#include "survey/study_server.h"

#include <httplib.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "core/csv.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/json_reader.h"
#include "survey/study_db.h"
#include "survey/study_order.h"

namespace campelo {
namespace fs = std::filesystem;

namespace {

constexpr size_t kMaxBody = 16 * 1024;

std::string Html(std::string text) {  // escapes text for an HTML page
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// A researcher's text as paragraphs (a blank line between two), every character escaped.
std::string Paragraphs(const std::string& text) {
  std::string out, paragraph;
  std::istringstream lines(text);
  auto flush = [&] {
    if (!paragraph.empty()) out += "<p>" + Html(paragraph) + "</p>";
    paragraph.clear();
  };
  for (std::string line; std::getline(lines, line);) {
    if (line.find_first_not_of(" \t\r") == std::string::npos)
      flush();
    else
      paragraph += (paragraph.empty() ? "" : " ") + line;
  }
  flush();
  return out;
}

std::string Page(const std::string& title, const std::string& body) {
  return "<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" "
         "content=\"width=device-width\"><title>" +
         Html(title) +
         "</title><style>body{font-family:Georgia,serif;background:#f4efe4;color:#2b2118;"
         "max-width:1100px;margin:2em auto;padding:0 1em}.pair{display:flex;gap:1.5em;"
         "justify-content:center}.pair figure{margin:0;text-align:center}.pair "
         "img{height:min(60vh,420px);width:auto;max-width:48vw;"
         "border:1px solid #8a7a66}.scale{display:flex;gap:.4em;justify-content:"
         "center;margin:1.2em 0}.scale button{font-size:1.2em;min-width:2.6em;padding:.4em}"
         ".ends{display:flex;justify-content:space-between;max-width:40em;margin:0 auto}"
         "progress{width:100%}.error{color:#8b1a1a}</style></head><body>" +
         body + "</body></html>";
}

// What a characteristic asks, in plain words.
std::string Judge(const std::string& characteristic) {
  if (characteristic == "lines")
    return "How alike are the <b>lines</b> of the two images — their weight, length and how "
           "they are drawn?";
  if (characteristic == "illumination")
    return "How alike is the <b>light and shade</b> of the two images — where the light falls, "
           "how the shadows and highlights are laid?";
  return "How alike are the two images as <b>drawings</b> — lines, light and shade together?";
}

bool ParseInt(const std::string& text, int* value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  return ec == std::errc() && ptr == end && !text.empty();
}

void Fail(httplib::Response& res, int status, const std::string& why) {
  res.status = status;
  res.set_content(Page("Error", "<h1>Sorry</h1><p class=\"error\">" + Html(why) + "</p>"),
                  "text/html; charset=utf-8");
}

}  // namespace

bool StudyServerOptions::IsValid(std::string* why) const {
  if (study_dir.empty()) return *why = "the study folder is missing", false;
  if (db_path.empty()) return *why = "--db: the votes database is missing", false;
  if (port < 0 || port > 65535) return *why = "--port must be 0..65535", false;
  if (scale_lo >= scale_hi) return *why = "the vote scale must run from low to high", false;
  if (control_gap < 0 || control_gap > 1000) return *why = "--control-gap must be 0..1000", false;
  return true;
}

StudyDefinition LoadStudyFolder(const std::string& dir) {
  const std::string questions = (fs::path(dir) / "questions.csv").string();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw FileError(dir, "not a study folder");
  if (!fs::is_regular_file(questions, ec))
    throw FileError(dir, "a study folder needs questions.csv (the format survey report reads)");
  StudyDefinition study;
  for (const auto& [number, info] : LoadQuestionTable(questions)) {
    for (const char* side : {"render", "drawing"}) {
      const fs::path image =
          fs::path(dir) / "pairs" / ("q" + std::to_string(number) + "_" + side + ".png");
      if (!fs::is_regular_file(image, ec))
        throw FileError(image.string(), "missing: each question needs its pair's images");
    }
    study.questions.push_back(info);
    study.numbers.push_back(number);
    if (info.scale) {
      study.scale = info.scale;
      if (!info.low_label.empty()) study.low_label = info.low_label;
      if (!info.high_label.empty()) study.high_label = info.high_label;
    }
  }
  if (study.numbers.empty()) throw FileError(questions, "the study has no questions");
  const std::string texts = (fs::path(dir) / "texts.json").string();
  if (fs::is_regular_file(texts, ec)) {
    const nlohmann::json doc = ReadJsonFile(texts);  // the reader holds a reference
    JsonReader t(doc, texts);
    t.Read("intro", &study.intro);
    t.Read("instructions", &study.instructions);
    t.Read("consent", &study.consent);
    t.Read("thanks", &study.thanks);
    t.Finish();
  }
  return study;
}

void ServeStudy(const StudyServerOptions& options,
                const std::function<void(const std::string&, const std::string&)>& ready) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  const StudyDefinition study = LoadStudyFolder(options.study_dir);
  const VoteScale scale = study.scale.value_or(VoteScale{options.scale_lo, options.scale_hi});
  StudyDatabase db(options.db_path);
  const std::string admin = options.admin_token.empty() ? RandomToken() : options.admin_token;
  std::map<int, const QuestionInfo*> by_number;
  // Images go by names that say nothing of the question (a subject reading q7_render.png in the
  // page would know the order and which pair a control repeats): a hash of the file name and a
  // salt drawn when the server starts.
  const std::string salt = RandomToken();
  std::map<std::string, std::string> images;  // served name → file in pairs/; nothing else
  std::map<std::pair<int, std::string>, std::string> image_name;
  std::vector<std::pair<int, int>> controls;  // (original, control)
  for (const QuestionInfo& q : study.questions) {
    by_number[q.question] = &q;
    for (const char* side : {"render", "drawing"}) {
      const std::string file = "q" + std::to_string(q.question) + "_" + side + ".png";
      uint64_t h = 1469598103934665603ull;  // FNV-1a
      for (char c : salt + "/" + file) h = (h ^ uint8_t(c)) * 1099511628211ull;
      char name[24];
      std::snprintf(name, sizeof name, "%016llx.png", static_cast<unsigned long long>(h));
      images[name] = file, image_name[{q.question, side}] = name;
    }
    if (q.repeats) controls.emplace_back(q.repeats, q.question);
  }
  const fs::path pairs = fs::path(options.study_dir) / "pairs";

  httplib::Server server;
  server.set_payload_max_length(kMaxBody);
  server.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        try {
          std::rethrow_exception(ep);
        } catch (const InputError& e) {
          Fail(res, 400, e.what());
        } catch (const std::exception& e) {
          Fail(res, 500, std::string("the server failed: ") + e.what());
        }
      });
  auto link = [](const std::string& id, const std::string& token) {
    return "/q?s=" + id + "&t=" + token;  // both from safe alphabets: nothing to escape
  };

  server.Get("/", [&](const httplib::Request&, httplib::Response& res) {
    res.set_content(
        Page("A drawing study",
             "<h1>Comparing drawings</h1>" +
                 (study.intro.empty()
                      ? "<p>You will see " + std::to_string(study.numbers.size()) +
                            " pairs of images: on the left a computer rendering, on the right a "
                            "detail of an old drawing. There are no right answers.</p>"
                      : Paragraphs(study.intro)) +
                 "<p>For each of the " + std::to_string(study.numbers.size()) +
                 " pairs you give one mark from " + std::to_string(scale.lo) + " (" +
                 Html(study.low_label) + ") to " + std::to_string(scale.hi) + " (" +
                 Html(study.high_label) + ").</p>" +
                 (study.consent.empty() ? std::string()
                                        : "<section class=\"consent\"><h2>Consent</h2>" +
                                              Paragraphs(study.consent) + "</section>") +
                 "<form method=\"post\" action=\"/start\"><label>Your participant code "
                 "<input name=\"subject\" required pattern=\"[A-Za-z0-9_-]{1,40}\" autofocus>"
                 "</label> " +
                 (study.consent.empty()
                      ? std::string()
                      : "<label><input type=\"checkbox\" name=\"consent\" value=\"yes\" "
                        "required> I have read the above and agree to take part</label> ") +
                 "<button>Start</button></form>" +
                 (study.consent.empty() ? std::string()
                                        : "<p><a href=\"/declined\">I do not agree</a></p>")),
        "text/html; charset=utf-8");
  });

  server.Get("/declined", [&](const httplib::Request&, httplib::Response& res) {
    res.set_content(Page("Thank you",
                         "<h1>Thank you</h1><p>You chose not to take part. Nothing "
                         "was recorded; you can close this page.</p>"),
                    "text/html; charset=utf-8");
  });

  server.Post("/start", [&](const httplib::Request& req, httplib::Response& res) {
    const std::string id = req.get_param_value("subject");
    if (!StudyDatabase::IsValidSubjectId(id))
      return Fail(res, 400, "a participant code is 1–40 letters, digits, '_' or '-'");
    // No question and no record without consent, when the study asks for it.
    const bool consented = req.get_param_value("consent") == "yes";
    if (!study.consent.empty() && !consented)
      return Fail(res, 400, "this study starts only with your consent; nothing was recorded");
    std::mt19937 rng(std::random_device{}());
    const StudySubject s =
        db.StartSubject(id, ConstrainedOrder(study.numbers, controls, options.control_gap, rng),
                        !study.consent.empty() && consented);
    if (s.created) return res.set_redirect(link(id, s.token), 303);
    // An existing code: only its own link resumes it.
    if (req.get_param_value("token") == s.token) return res.set_redirect(link(id, s.token), 303);
    Fail(res, 403, "this participant code is taken; to continue, use the link you were given");
  });

  server.Get("/q", [&](const httplib::Request& req, httplib::Response& res) {
    const auto s = db.Subject(req.get_param_value("s"), req.get_param_value("t"));
    if (!s)
      return Fail(res, 403, "this link is not valid (participant code and token do not match)");
    const auto next =
        std::find_if(s->order.begin(), s->order.end(), [&](int q) { return !s->votes.count(q); });
    const size_t answered = s->votes.size(), total = s->order.size();
    if (next == s->order.end()) {
      res.set_content(
          Page("Thank you", "<h1>Thank you</h1><p>You have answered all " + std::to_string(total) +
                                " pairs. You can close this page.</p>" + Paragraphs(study.thanks)),
          "text/html; charset=utf-8");
      return;
    }
    const QuestionInfo& q = *by_number.at(*next);
    std::string buttons;
    for (int v = scale.lo; v <= scale.hi; ++v)
      buttons += "<button name=\"vote\" value=\"" + std::to_string(v) + "\">" + std::to_string(v) +
                 "</button>";
    const std::string n = std::to_string(q.question);
    res.set_content(
        Page("Pair " + std::to_string(answered + 1) + " of " + std::to_string(total),
             "<p>Pair " + std::to_string(answered + 1) + " of " + std::to_string(total) +
                 " <progress value=\"" + std::to_string(answered) + "\" max=\"" +
                 std::to_string(total) + "\"></progress></p><h2>" + Judge(q.characteristic) +
                 "</h2>" + Paragraphs(study.instructions) +
                 (q.text.empty() ? "" : "<p>" + Html(q.text) + "</p>") +
                 "<div class=\"pair\"><figure><img src=\"/img/" +
                 image_name.at({q.question, "render"}) +
                 "\" alt=\"rendering\">"
                 "<figcaption>rendering</figcaption></figure><figure><img src=\"/img/" +
                 image_name.at({q.question, "drawing"}) +
                 "\" alt=\"drawing\"><figcaption>drawing</figcaption></figure></div>"
                 "<form method=\"post\" action=\"/vote\" id=\"vote\"><input type=\"hidden\" "
                 "name=\"s\" value=\"" +
                 s->id + "\"><input type=\"hidden\" name=\"t\" value=\"" + s->token +
                 "\"><input type=\"hidden\" name=\"q\" value=\"" + n + "\"><div class=\"scale\">" +
                 buttons + "</div><div class=\"ends\"><span>" + Html(study.low_label) +
                 "</span><span>" + Html(study.high_label) +
                 "</span></div></form><p>Keys: the digits " +
                 std::to_string(std::max(0, scale.lo)) + "–" +
                 std::to_string(std::min(9, scale.hi)) +
                 " answer at once; Tab moves between the marks and Enter gives the one chosen. "
                 "Your link resumes where you stop: <a href=\"" +
                 link(s->id, s->token) +
                 "\">keep it</a>.</p><script>document.addEventListener('keydown',function(e){"
                 "if(e.key>='0'&&e.key<='9'){var "
                 "b=document.querySelector('button[value=\"'+e.key+'\"]');"
                 "if(b){e.preventDefault();b.click();}}});</script>"),
        "text/html; charset=utf-8");
  });

  server.Post("/vote", [&](const httplib::Request& req, httplib::Response& res) {
    int question = 0, vote = 0;
    if (!ParseInt(req.get_param_value("q"), &question) || !by_number.count(question))
      return Fail(res, 400, "no such question in this study");
    if (!ParseInt(req.get_param_value("vote"), &vote) || vote < scale.lo || vote > scale.hi)
      return Fail(res, 400,
                  "a mark is a whole number from " + std::to_string(scale.lo) + " to " +
                      std::to_string(scale.hi));
    const std::string id = req.get_param_value("s"), token = req.get_param_value("t");
    if (!StudyDatabase::IsValidSubjectId(id)) return Fail(res, 400, "not a participant code");
    if (!db.Vote(id, token, question, vote))
      return Fail(res, 403, "this link is not valid (participant code and token do not match)");
    res.set_redirect(link(id, token), 303);  // the vote is committed: now the next page
  });

  server.Get(R"(/img/([^/]+))", [&](const httplib::Request& req, httplib::Response& res) {
    const auto it = images.find(req.matches[1]);
    if (it == images.end()) return Fail(res, 404, "no such image in this study");
    res.set_content(ReadWholeFile((pairs / it->second).string()), "image/png");
  });

  server.Get("/admin", [&](const httplib::Request& req, httplib::Response& res) {
    if (req.get_param_value("t") != admin) return Fail(res, 403, "the admin page needs its token");
    const StudyDatabase::Progress p = db.Count(study.numbers.size());
    res.set_content(
        Page("Study progress", "<h1>Study progress</h1><p>" + std::to_string(p.subjects) +
                                   " participants started, " + std::to_string(p.finished) +
                                   " finished; " + std::to_string(p.votes) + " votes.</p>"),
        "text/html; charset=utf-8");
  });

  int port = options.port;
  if (port == 0) {
    port = server.bind_to_any_port(options.host);
    if (port < 0) throw EnvironmentError("survey serve: cannot bind " + options.host);
  } else if (!server.bind_to_port(options.host, port)) {
    throw EnvironmentError("survey serve: cannot listen on " + options.host + ":" +
                           std::to_string(port) + " (in use? try another --port)");
  }
  ready("http://" + options.host + ":" + std::to_string(port) + "/", admin);
  server.listen_after_bind();
}

std::string ExportStudyVotes(const std::string& db_path, const std::string& study_dir) {
  std::error_code ec;
  if (!fs::is_regular_file(db_path, ec)) throw FileError(db_path, "no such study database");
  StudyDatabase db(db_path);
  const auto votes = db.AllVotes();
  std::vector<int> questions;
  if (!study_dir.empty()) {
    questions = LoadStudyFolder(study_dir).numbers;
  } else {
    std::set<int> seen;
    for (const auto& [subject, answers] : votes)
      for (const auto& [q, v] : answers) seen.insert(q);
    questions.assign(seen.begin(), seen.end());
  }
  return VotesToWideCsv(votes, questions);
}

std::string ExportStudyVotesLong(const std::string& db_path, const std::string& study_dir) {
  std::error_code ec;
  if (!fs::is_regular_file(db_path, ec)) throw FileError(db_path, "no such study database");
  std::string scale;
  if (!study_dir.empty()) {
    const StudyDefinition study = LoadStudyFolder(study_dir);
    scale = study.scale.value_or(VoteScale{}).Text();
  }
  StudyDatabase db(db_path);
  std::vector<StudyDatabase::StoredVote> votes = db.LongVotes();
  // The time a subject took over a pair: since their previous vote, or since they started.
  std::map<std::pair<std::string, int>, std::string> response;
  std::map<std::string, std::vector<const StudyDatabase::StoredVote*>> by_subject;
  for (const auto& v : votes) by_subject[v.subject].push_back(&v);
  for (auto& [subject, mine] : by_subject) {
    std::sort(mine.begin(), mine.end(), [](const auto* a, const auto* b) {
      return a->answered_ms.value_or(0) < b->answered_ms.value_or(0);
    });
    std::optional<int64_t> before = mine.front()->started_ms;
    for (const auto* v : mine) {
      if (before && v->answered_ms)
        response[{subject, v->question}] = std::to_string(*v->answered_ms - *before);
      before = v->answered_ms;
    }
  }
  std::string out =
      "subject,question,vote,position,started,answered,response_ms,scale,consent_ms\n";
  for (const auto& v : votes)
    out += CsvField(v.subject) + "," + std::to_string(v.question) + "," + std::to_string(v.vote) +
           "," + (v.position ? std::to_string(v.position) : std::string()) + "," +
           CsvField(v.started) + "," + CsvField(v.answered) + "," +
           response[{v.subject, v.question}] + "," + scale + "," +
           (v.consent_ms ? std::to_string(*v.consent_ms) : std::string()) + "\n";
  return out;
}

}  // namespace campelo
