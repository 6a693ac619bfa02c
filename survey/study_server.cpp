#include "survey/study_server.h"

#include <httplib.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <sstream>

#include "core/csv.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/format.h"
#include "core/json_reader.h"
#include "core/sha256.h"
#include "survey/connection_deadline.h"
#include "survey/study_db.h"
#include "survey/study_order.h"

namespace campelo {
namespace fs = std::filesystem;

namespace {

// cpp-httplib refuses a form body over 8 kB (CPPHTTPLIB_FORM_URL_ENCODED_PAYLOAD_MAX_LENGTH)
// whatever the payload limit: one limit, the one that holds.
constexpr size_t kMaxBody = 8 * 1024;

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
  if (max_subjects < 1 || max_subjects > 1000000)
    return *why = "--max-subjects must be 1..1000000", false;
  if (starts_per_minute < 1 || starts_per_minute > 100000)
    return *why = "--starts-per-minute must be 1..100000", false;
  if (threads < 2 || threads > 1024) return *why = "--threads must be 2..1024", false;
  if (!(connection_seconds >= 1 && connection_seconds <= 3600))
    return *why = "--connection-deadline must be 1..3600 seconds", false;
  return true;
}

// The two images of a question, as pairs/ names them: (left-by-default, right-by-default).
std::pair<std::string, std::string> PairSides(const QuestionInfo& q) {
  return q.kind == "choice" ? std::pair{std::string("a"), std::string("b")}
                            : std::pair{std::string("render"), std::string("drawing")};
}

StudyDefinition LoadStudyFolder(const std::string& dir) {
  const std::string questions = (fs::path(dir) / "questions.csv").string();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw FileError(dir, "not a study folder");
  if (!fs::is_regular_file(questions, ec))
    throw FileError(dir, "a study folder needs questions.csv (the format survey report reads)");
  StudyDefinition study;
  std::string fingerprint = FileSha256Hex(questions);
  for (const auto& [number, info] : LoadQuestionTable(questions)) {
    const auto [first, second] = PairSides(info);
    for (const std::string& side : {first, second}) {
      const fs::path image =
          fs::path(dir) / "pairs" / ("q" + std::to_string(number) + "_" + side + ".png");
      if (!fs::is_regular_file(image, ec))
        throw FileError(image.string(), "missing: each question needs its pair's images");
      fingerprint += FileSha256Hex(image.string());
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
  study.fingerprint = Sha256Hex(fingerprint);
  const std::string texts = (fs::path(dir) / "texts.json").string();
  if (fs::is_regular_file(texts, ec)) {
    const nlohmann::json doc = ReadJsonFile(texts);  // the reader holds a reference
    JsonReader t(doc, texts);
    t.Read("intro", &study.intro);
    t.Read("instructions", &study.instructions);
    t.Read("consent", &study.consent);
    t.Read("thanks", &study.thanks);
    study.fields = ReadStudyFields(t, "demographics");
    t.Finish();
  }
  return study;
}

namespace {

// The start page's questions about the subject, as form inputs named f_<name>.
std::string FieldsForm(const std::vector<StudyField>& fields) {
  std::string html;
  for (const StudyField& f : fields) {
    const std::string name = "f_" + f.name, req = f.required ? " required" : "";
    html += "<p><label>" + Html(f.label) + (f.required ? "" : " (optional)") + " ";
    if (f.type == "choice") {
      html += "<select name=\"" + name + "\"" + req + "><option value=\"\"></option>";
      for (const std::string& o : f.options)
        html += "<option value=\"" + Html(o) + "\">" + Html(o) + "</option>";
      html += "</select>";
    } else if (f.type == "number") {
      html += "<input type=\"number\" step=\"any\" name=\"" + name + "\" min=\"" +
              ShortestDecimal(f.min) + "\" max=\"" + ShortestDecimal(f.max) + "\"" + req + ">";
    } else {
      html += "<input type=\"text\" name=\"" + name + "\" maxlength=\"" +
              std::to_string(f.max_length) + "\"" + req + ">";
    }
    html += "</label></p>";
  }
  return html;
}

}  // namespace

void ServeStudy(const StudyServerOptions& options,
                const std::function<void(const std::string&, const std::string&)>& ready) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  const StudyDefinition study = LoadStudyFolder(options.study_dir);
  const VoteScale scale = study.scale.value_or(VoteScale{options.scale_lo, options.scale_hi});
  StudyDatabase db(options.db_path);
  db.BindStudy(study.fingerprint);
  {
    // The study folder remembers where its votes are, so that `study build` never replaces
    // pairs that votes were cast against (best effort: a read-only study folder is served too).
    const std::string list = (fs::path(options.study_dir) / "databases.txt").string();
    const std::string db_path = fs::absolute(options.db_path).lexically_normal().string();
    std::string known;
    std::error_code ec;
    if (fs::is_regular_file(list, ec)) known = ReadWholeFile(list);
    if (("\n" + known).find("\n" + db_path + "\n") == std::string::npos) {
      try {
        WriteTextAtomically(list, known + db_path + "\n");
      } catch (const std::exception&) {
      }
    }
  }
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
    const auto [first, second] = PairSides(q);
    for (const std::string& side : {first, second}) {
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
  const bool any_rating = std::any_of(study.questions.begin(), study.questions.end(),
                                      [](const QuestionInfo& q) { return q.kind != "choice"; });
  const bool any_choice = std::any_of(study.questions.begin(), study.questions.end(),
                                      [](const QuestionInfo& q) { return q.kind == "choice"; });

  httplib::Server server;
  server.new_task_queue = [threads = options.threads] { return new httplib::ThreadPool(threads); };
  server.set_payload_max_length(kMaxBody);
  server.set_read_timeout(5, 0);
  server.set_write_timeout(5, 0);
  server.set_keep_alive_timeout(2);
  // One range at a time: cpp-httplib answers a Range of 1,000 parts with the image 1,000 times
  // over in a multipart body.
  server.set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
    if (req.has_header("Range") && req.get_header_value("Range").find(',') != std::string::npos) {
      res.status = 416;
      res.set_content("one byte range at a time\n", "text/plain");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  // Starts per address in the last minute (times in seconds), and the study's subject count.
  std::mutex starts_mutex;
  std::map<std::string, std::vector<double>> recent_starts;
  server.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        try {
          std::rethrow_exception(ep);
        } catch (const InputError& e) {
          Fail(res, 400, e.what());
        } catch (const EnvironmentError& e) {
          // The machine's trouble (a full disk): the subject may try again; the path and the
          // reason are the researcher's, on the server's terminal.
          std::fprintf(stderr, "campelo: survey serve: %s\n", e.what());
          Fail(res, 503, "the study cannot record answers just now; please try again in a while");
        } catch (const std::exception& e) {
          Fail(res, 500, std::string("the server failed: ") + e.what());
        }
      });
  auto link = [](const std::string& id, const std::string& token) {
    return "/q?s=" + id + "&t=" + token;  // both from safe alphabets: nothing to escape
  };

  server.Get("/", [&](const httplib::Request&, httplib::Response& res) {
    const std::string n = std::to_string(study.numbers.size());
    std::string how;
    if (any_rating)
      how += "<p>For each pair you give one mark from " + std::to_string(scale.lo) + " (" +
             Html(study.low_label) + ") to " + std::to_string(scale.hi) + " (" +
             Html(study.high_label) + ").</p>";
    if (any_choice)
      how +=
          "<p>Where you are asked which of two images, choose one of them: there is no "
          "\"both\" or \"neither\"; when unsure, go with your first impression.</p>";
    res.set_content(
        Page("A drawing study",
             "<h1>Comparing drawings</h1>" +
                 (study.intro.empty()
                      ? "<p>You will see " + n +
                            " pairs of images: computer renderings and details of old "
                            "drawings. There are no right answers.</p>"
                      : Paragraphs(study.intro)) +
                 how +
                 (study.consent.empty() ? std::string()
                                        : "<section class=\"consent\"><h2>Consent</h2>" +
                                              Paragraphs(study.consent) + "</section>") +
                 "<form method=\"post\" action=\"/start\"><p><label>Your participant code "
                 "<input name=\"subject\" required pattern=\"[A-Za-z0-9_-]{1,40}\" autofocus>"
                 "</label></p>" +
                 FieldsForm(study.fields) +
                 (study.consent.empty()
                      ? std::string()
                      : "<p><label><input type=\"checkbox\" name=\"consent\" value=\"yes\" "
                        "required> I have read the above and agree to take part</label></p>") +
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
    {
      const double now =
          std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
              .count();
      std::lock_guard lock(starts_mutex);
      if (recent_starts.size() > 100000) recent_starts.clear();  // a flood of addresses
      std::vector<double>& mine = recent_starts[req.remote_addr];
      mine.erase(std::remove_if(mine.begin(), mine.end(), [&](double t) { return t < now - 60; }),
                 mine.end());
      if (int(mine.size()) >= options.starts_per_minute)
        return Fail(res, 429, "too many starts from this address; wait a minute");
      mine.push_back(now);
    }
    const std::string id = req.get_param_value("subject");
    if (!StudyDatabase::IsValidSubjectId(id))
      return Fail(res, 400, "a participant code is 1–40 letters, digits, '_' or '-'");
    // No question and no record without consent, when the study asks for it.
    const bool consented = req.get_param_value("consent") == "yes";
    if (!study.consent.empty() && !consented)
      return Fail(res, 400, "this study starts only with your consent; nothing was recorded");
    std::map<std::string, std::string> answers;
    for (const StudyField& f : study.fields)
      if (req.has_param("f_" + f.name)) answers[f.name] = req.get_param_value("f_" + f.name);
    const nlohmann::json kept = CheckFieldAnswers(study.fields, answers);  // 400 with its words
    // An existing code: only its own link resumes it (and a resumed subject is not a new one
    // for the study's cap).
    const std::string given = req.get_param_value("token");
    if (db.Subject(id, given)) return res.set_redirect(link(id, given), 303);
    if (db.Count(study.numbers.size()).subjects >= options.max_subjects)
      return Fail(res, 503, "this study has all the participants it needs; thank you");
    std::mt19937 rng(std::random_device{}());
    const StudySubject s = db.StartSubject(
        id,
        [&](int subjects_before) {
          SubjectPlan plan;
          plan.order = ConstrainedOrder(study.numbers, controls, options.control_gap, rng);
          plan.swapped = CounterbalancedSides(plan.order, subjects_before);
          return plan;
        },
        !study.consent.empty() && consented, study.fields.empty() ? "" : kept.dump());
    if (s.created) return res.set_redirect(link(id, s.token), 303);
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
    const size_t position = size_t(next - s->order.begin());
    const QuestionInfo& q = *by_number.at(*next);
    const bool choice = q.kind == "choice";
    // The sides this subject sees this pair on (older databases: the default sides).
    const bool swapped = position < s->swapped.size() && s->swapped[position];
    auto [left, right] = PairSides(q);
    if (swapped) std::swap(left, right);
    auto caption = [&](const std::string& side) {
      return side == "render"    ? std::string("rendering")
             : side == "drawing" ? std::string("drawing")
                                 : std::string();  // a choice names no condition
    };
    auto figure = [&](const std::string& side, const char* where) {
      const std::string alt = choice ? std::string("the ") + where + " image" : caption(side);
      return "<figure><img src=\"/img/" + image_name.at({q.question, side}) + "\" alt=\"" + alt +
             "\">" + (choice ? "" : "<figcaption>" + caption(side) + "</figcaption>") + "</figure>";
    };
    // The form names the pair by its place in this subject's order, not by question number.
    std::string form =
        "<form method=\"post\" action=\"/vote\" id=\"vote\"><input type=\"hidden\" "
        "name=\"s\" value=\"" +
        s->id + "\"><input type=\"hidden\" name=\"t\" value=\"" + s->token +
        "\"><input type=\"hidden\" name=\"p\" value=\"" + std::to_string(position + 1) + "\">";
    std::string keys;
    if (choice) {
      form +=
          "<div class=\"scale\"><button name=\"choice\" value=\"left\">the left one</button>"
          "<button name=\"choice\" value=\"right\">the right one</button></div></form>";
      keys = "Keys: ← chooses the left image, → the right one";
    } else {
      form += "<div class=\"scale\">";
      for (int v = scale.lo; v <= scale.hi; ++v)
        form += "<button name=\"vote\" value=\"" + std::to_string(v) + "\">" + std::to_string(v) +
                "</button>";
      form += "</div><div class=\"ends\"><span>" + Html(study.low_label) + "</span><span>" +
              Html(study.high_label) + "</span></div></form>";
      keys = "Keys: the digits " + std::to_string(std::max(0, scale.lo)) + "–" +
             std::to_string(std::min(9, scale.hi)) + " answer at once";
    }
    const std::string prompt =
        choice ? "<h2>" +
                     Html(q.text.empty() ? "Which of the two is closer to a drawing by hand?"
                                         : q.text) +
                     "</h2>"
               : "<h2>" + Judge(q.characteristic) + "</h2>" +
                     (q.text.empty() ? "" : "<p>" + Html(q.text) + "</p>");
    res.set_content(
        Page("Pair " + std::to_string(answered + 1) + " of " + std::to_string(total),
             "<p>Pair " + std::to_string(answered + 1) + " of " + std::to_string(total) +
                 " <progress value=\"" + std::to_string(answered) + "\" max=\"" +
                 std::to_string(total) + "\"></progress></p>" + prompt +
                 Paragraphs(study.instructions) + "<div class=\"pair\">" + figure(left, "left") +
                 figure(right, "right") + "</div>" + form + "<p>" + keys +
                 "; Tab moves between the buttons and Enter gives the one chosen. Your link "
                 "resumes where you stop: <a href=\"" +
                 link(s->id, s->token) +
                 "\">keep it</a>.</p><script>document.addEventListener('keydown',function(e){"
                 "var k=e.key,v=k=='ArrowLeft'?'left':k=='ArrowRight'?'right':"
                 "(k.length==1&&k>='0'&&k<='9')?k:'';if(!v)return;"
                 "var b=document.querySelector('button[value=\"'+v+'\"]');"
                 "if(b){e.preventDefault();b.click();}});"
                 "</script>"),
        "text/html; charset=utf-8");
  });

  server.Post("/vote", [&](const httplib::Request& req, httplib::Response& res) {
    const std::string id = req.get_param_value("s"), token = req.get_param_value("t");
    if (!StudyDatabase::IsValidSubjectId(id)) return Fail(res, 400, "not a participant code");
    const auto s = db.Subject(id, token);
    if (!s)
      return Fail(res, 403, "this link is not valid (participant code and token do not match)");
    int position = 0;
    if (!ParseInt(req.get_param_value("p"), &position) || position < 1 ||
        size_t(position) > s->order.size() || !by_number.count(s->order[size_t(position - 1)]))
      return Fail(res, 400, "no such pair in this study");
    const int question = s->order[size_t(position - 1)];
    const QuestionInfo& q = *by_number.at(question);
    int vote = 0;
    if (q.kind == "choice") {
      const std::string side = req.get_param_value("choice");
      if (side != "left" && side != "right")
        return Fail(res, 400, "choose the left or the right image");
      const bool swapped =
          size_t(position - 1) < s->swapped.size() && s->swapped[size_t(position - 1)];
      vote = (side == "right") != swapped ? 1 : 0;  // 0: A chosen, 1: B
    } else if (!ParseInt(req.get_param_value("vote"), &vote) || vote < scale.lo ||
               vote > scale.hi) {
      return Fail(res, 400,
                  "a mark is a whole number from " + std::to_string(scale.lo) + " to " +
                      std::to_string(scale.hi));
    }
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
    if (!SecretsEqual(req.get_param_value("t"), admin))
      return Fail(res, 403, "the admin page needs its token");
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
  const ConnectionDeadline deadline(port, options.connection_seconds);
  ready("http://" + options.host + ":" + std::to_string(port) + "/", admin);
  server.listen_after_bind();
}

std::string ExportStudyVotes(const std::string& db_path, const std::string& study_dir) {
  std::error_code ec;
  if (!fs::is_regular_file(db_path, ec)) throw FileError(db_path, "no such study database");
  StudyDatabase db(db_path);
  auto votes = db.AllVotes();
  std::vector<int> questions;
  if (!study_dir.empty()) {
    // The wide layout is the ratings' (`survey report`); choices go in the long export.
    for (const QuestionInfo& q : LoadStudyFolder(study_dir).questions)
      if (q.kind == "choice")
        for (auto& [subject, answers] : votes) answers.erase(q.question);
      else
        questions.push_back(q.question);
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
  std::map<int, QuestionInfo> questions;
  if (!study_dir.empty()) {
    const StudyDefinition study = LoadStudyFolder(study_dir);
    scale = study.scale.value_or(VoteScale{}).Text();
    for (const QuestionInfo& q : study.questions) questions[q.question] = q;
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
      "subject,question,kind,vote,choice,left,position,started,answered,response_ms,scale,"
      "consent_ms\n";
  const QuestionInfo unknown;  // without the study folder a vote is taken as a rating
  for (const auto& v : votes) {
    const auto info = questions.find(v.question);
    const QuestionInfo& q = info != questions.end() ? info->second : unknown;
    const bool choice = q.kind == "choice";
    const std::string left =
        v.swapped ? (*v.swapped ? PairSides(q).second : PairSides(q).first) : "";
    out += CsvField(v.subject) + "," + std::to_string(v.question) + "," +
           (choice ? "choice," : "rating,") +
           (choice ? std::string(",") + (v.vote ? "b" : "a") : std::to_string(v.vote) + ",") + "," +
           left + "," + (v.position ? std::to_string(v.position) : std::string()) + "," +
           CsvField(v.started) + "," + CsvField(v.answered) + "," +
           response[{v.subject, v.question}] + "," + (choice ? std::string() : scale) + "," +
           (v.consent_ms ? std::to_string(*v.consent_ms) : std::string()) + "\n";
  }
  return out;
}

std::string ExportStudySubjects(const std::string& db_path, const std::string& study_dir) {
  std::error_code ec;
  if (!fs::is_regular_file(db_path, ec)) throw FileError(db_path, "no such study database");
  std::vector<StudyField> fields;
  if (!study_dir.empty()) fields = LoadStudyFolder(study_dir).fields;
  StudyDatabase db(db_path);
  const std::vector<StudyDatabase::StoredSubject> subjects = db.Subjects();
  // Without the study folder, the fields any subject answered (by name).
  if (study_dir.empty()) {
    std::set<std::string> names;
    for (const auto& s : subjects)
      if (const auto a = nlohmann::json::parse(s.answers, nullptr, false); a.is_object())
        for (const auto& [name, value] : a.items()) names.insert(name);
    for (const std::string& name : names) {
      StudyField f;
      f.name = f.label = name;
      fields.push_back(f);
    }
  }
  std::string out = "subject,started,consent_ms,votes";
  for (const StudyField& f : fields) out += "," + f.name;
  out += "\n";
  for (const auto& s : subjects) {
    const nlohmann::json answers = s.answers.empty()
                                       ? nlohmann::json::object()
                                       : nlohmann::json::parse(s.answers, nullptr, false);
    out += CsvTextField(s.id) + "," + CsvField(s.started) + "," +
           (s.consent_ms ? std::to_string(*s.consent_ms) : std::string()) + "," +
           std::to_string(s.votes);
    for (const StudyField& f : fields) {
      out += ",";
      if (!answers.is_object() || !answers.contains(f.name)) continue;
      const nlohmann::json& a = answers.at(f.name);
      out += a.is_string()   ? CsvTextField(a.get<std::string>())
             : a.is_number() ? ShortestDecimal(a.get<double>())
                             : std::string();
    }
    out += "\n";
  }
  return out;
}

}  // namespace campelo
