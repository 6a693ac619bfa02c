#include "survey/study_db.h"

#include <fcntl.h>
#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <random>
#include <sstream>

#include "core/csv.h"
#include "core/error.h"
#include "core/sha256.h"

namespace campelo {
namespace {

// The database's trouble that is the machine's, not the file's: a full or read-only disk, an
// I/O error, a lock held too long, no memory. Exit 1 (the server: 503), with SQLite's reason.
bool IsEnvironmentFailure(int rc) {
  switch (rc & 0xff) {  // the primary code of an extended one
    case SQLITE_FULL:
    case SQLITE_IOERR:
    case SQLITE_READONLY:
    case SQLITE_CANTOPEN:
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
    case SQLITE_NOMEM:
    case SQLITE_PERM:
      return true;
    default:
      return false;
  }
}

[[noreturn]] void ThrowDatabaseError(sqlite3* db, int rc, const std::string& path,
                                     const std::string& doing) {
  const std::string why = sqlite3_errmsg(db);
  if (IsEnvironmentFailure(rc))
    throw EnvironmentError(path + ": the study database cannot be " + doing + " (" + why + ")");
  throw FileError(path, "database: " + why);
}

// A prepared statement, finalised when it goes out of scope.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::string& path) : path_(path) {
    if (const int rc = sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr); rc != SQLITE_OK)
      ThrowDatabaseError(db, rc, path, "read");
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement& Bind(int i, const std::string& text) {
    sqlite3_bind_text(stmt_, i, text.c_str(), int(text.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& Bind(int i, int value) {
    sqlite3_bind_int(stmt_, i, value);
    return *this;
  }
  Statement& Bind(int i, int64_t value) {
    sqlite3_bind_int64(stmt_, i, value);
    return *this;
  }
  bool Step() {  // true: a row
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    ThrowDatabaseError(sqlite3_db_handle(stmt_), rc, path_, "written");
  }
  std::string Text(int column) const {
    const auto* t = sqlite3_column_text(stmt_, column);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  int Int(int column) const { return sqlite3_column_int(stmt_, column); }
  std::optional<int64_t> Int64(int column) const {
    if (sqlite3_column_type(stmt_, column) == SQLITE_NULL) return std::nullopt;
    return sqlite3_column_int64(stmt_, column);
  }

 private:
  sqlite3_stmt* stmt_ = nullptr;
  std::string path_;
};

// Milliseconds since the epoch: CURRENT_TIMESTAMP keeps whole seconds, too coarse for the
// time a subject took over one pair.
int64_t NowMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string JoinOrder(const std::vector<int>& order) {
  std::string s;
  for (int q : order) s += (s.empty() ? "" : ",") + std::to_string(q);
  return s;
}

std::string JoinSides(const std::vector<bool>& swapped) {
  std::string s;
  for (bool b : swapped) s += b ? '1' : '0';
  return s;
}

std::vector<bool> SplitSides(const std::string& s) {
  std::vector<bool> swapped;
  for (char c : s) swapped.push_back(c == '1');
  return swapped;
}

std::vector<int> SplitOrder(const std::string& s) {
  std::vector<int> order;
  std::istringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) order.push_back(std::stoi(item));
  return order;
}

// A token is kept as its SHA-256 ("sha256:" + hex): the database file then opens no subject's
// link. Databases made before keep clear tokens, still compared in constant time.
std::string StoredToken(const std::string& token) { return "sha256:" + Sha256Hex(token); }

bool TokenMatches(const std::string& stored, const std::string& given) {
  if (given.empty() || stored.empty()) return false;
  if (stored.rfind("sha256:", 0) == 0) return SecretsEqual(stored.substr(7), Sha256Hex(given));
  return SecretsEqual(stored, given);
}

}  // namespace

std::string RandomToken() {
  std::random_device device;
  std::string token;
  for (int i = 0; i < 4; ++i) {
    char part[9];
    std::snprintf(part, sizeof part, "%08x", unsigned(device()));
    token += part;
  }
  return token;
}

bool StudyDatabase::IsValidSubjectId(const std::string& id) {
  return !id.empty() && id.size() <= 40 && std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

StudyDatabase::StudyDatabase(const std::string& path) : path_(path) {
  // Created readable by its owner only (it holds who took part and when); SQLite gives its
  // -wal and -shm files the database's mode.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd >= 0) ::close(fd);
  if (sqlite3_open_v2(path.c_str(), &db_,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "cannot open";
    sqlite3_close(db_);
    throw FileError(path, "cannot open the study database: " + why);
  }
  sqlite3_busy_timeout(db_, 5000);
  try {
    Exec("PRAGMA journal_mode=WAL");
    Exec("PRAGMA synchronous=FULL");  // an acknowledged vote survives a power cut, not only a kill
    Exec(
        "CREATE TABLE IF NOT EXISTS subjects (id TEXT PRIMARY KEY, token TEXT NOT NULL, "
        "question_order TEXT NOT NULL, started TEXT DEFAULT CURRENT_TIMESTAMP)");
    Exec(
        "CREATE TABLE IF NOT EXISTS votes (subject TEXT NOT NULL REFERENCES subjects(id), "
        "question INTEGER NOT NULL, vote INTEGER NOT NULL, at TEXT DEFAULT CURRENT_TIMESTAMP, "
        "PRIMARY KEY (subject, question))");
    // Millisecond times, added to databases made before they were kept (their rows stay NULL).
    for (const auto& [table, column] : {std::pair{"subjects", "started_ms INTEGER"},
                                        {"subjects", "consent_ms INTEGER"},
                                        {"votes", "at_ms INTEGER"},
                                        {"subjects", "sides TEXT"},
                                        {"subjects", "answers TEXT"}}) {
      const std::string name = std::string(column).substr(0, std::string(column).find(' '));
      bool has = false;
      Statement info(db_, (std::string("PRAGMA table_info(") + table + ")").c_str(), path_);
      while (info.Step()) has = has || info.Text(1) == name;
      if (!has) Exec((std::string("ALTER TABLE ") + table + " ADD COLUMN " + column).c_str());
    }
    Exec("CREATE TABLE IF NOT EXISTS study (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
  } catch (...) {
    sqlite3_close(db_);
    throw;
  }
}

StudyDatabase::~StudyDatabase() { sqlite3_close(db_); }

void StudyDatabase::Exec(const char* sql) {
  char* error = nullptr;
  if (const int rc = sqlite3_exec(db_, sql, nullptr, nullptr, &error); rc != SQLITE_OK) {
    const std::string why = error ? error : "error";
    sqlite3_free(error);
    if (IsEnvironmentFailure(rc))
      throw EnvironmentError(path_ + ": the study database cannot be written (" + why + ")");
    throw FileError(path_, "not a campelo study database (" + why + ")");
  }
}

void StudyDatabase::BindStudy(const std::string& fingerprint) {
  std::lock_guard lock(mutex_);
  Statement find(db_, "SELECT value FROM study WHERE key = 'fingerprint'", path_);
  if (find.Step()) {
    if (find.Text(0) != fingerprint)
      throw FileError(path_,
                      "holds the votes of another study (its questions or images differ from "
                      "this study folder's): give this study a new --db");
    return;
  }
  Statement put(db_, "INSERT INTO study (key, value) VALUES ('fingerprint', ?)", path_);
  put.Bind(1, fingerprint).Step();
}

int StudyDatabase::VoteCount() {
  std::lock_guard lock(mutex_);
  Statement count(db_, "SELECT COUNT(*) FROM votes", path_);
  return count.Step() ? count.Int(0) : 0;
}

StudySubject StudyDatabase::StartSubject(const std::string& id,
                                         const std::function<SubjectPlan(int)>& plan,
                                         bool consented, const std::string& answers) {
  if (!IsValidSubjectId(id)) throw InputError("a subject id is 1–40 letters, digits, '_' or '-'");
  std::lock_guard lock(mutex_);
  {
    Statement find(db_, "SELECT token FROM subjects WHERE id = ?", path_);
    find.Bind(1, id);
    if (find.Step()) {
      StudySubject s;
      s.id = id;
      return s;  // not created: only Subject() with the subject's own token opens it
    }
  }
  int before = 0;
  {
    Statement count(db_, "SELECT COUNT(*) FROM subjects", path_);
    if (count.Step()) before = count.Int(0);
  }
  SubjectPlan p = plan(before);
  StudySubject s;
  s.id = id, s.token = RandomToken(), s.order = std::move(p.order), s.created = true;
  s.swapped = std::move(p.swapped);
  const int64_t now = NowMs();
  Statement insert(db_,
                   "INSERT INTO subjects (id, token, question_order, started_ms, consent_ms, "
                   "sides, answers) VALUES (?, ?, ?, ?, ?, ?, ?)",
                   path_);
  insert.Bind(1, id).Bind(2, StoredToken(s.token)).Bind(3, JoinOrder(s.order)).Bind(4, now);
  if (consented) insert.Bind(5, now);  // unbound: NULL
  insert.Bind(6, JoinSides(s.swapped));
  if (!answers.empty()) insert.Bind(7, answers);
  insert.Step();
  return s;
}

std::optional<StudySubject> StudyDatabase::Subject(const std::string& id,
                                                   const std::string& token) {
  std::lock_guard lock(mutex_);
  Statement find(db_, "SELECT token, question_order, sides FROM subjects WHERE id = ?", path_);
  find.Bind(1, id);
  if (!find.Step() || !TokenMatches(find.Text(0), token)) return std::nullopt;
  StudySubject s;
  s.id = id, s.token = token, s.order = SplitOrder(find.Text(1));
  s.swapped = SplitSides(find.Text(2));
  if (s.swapped.size() != s.order.size()) s.swapped.clear();
  Statement votes(db_, "SELECT question, vote FROM votes WHERE subject = ?", path_);
  votes.Bind(1, id);
  while (votes.Step()) s.votes[votes.Int(0)] = votes.Int(1);
  return s;
}

bool StudyDatabase::Vote(const std::string& id, const std::string& token, int question, int vote) {
  std::lock_guard lock(mutex_);
  Exec("BEGIN IMMEDIATE");
  try {
    Statement find(db_, "SELECT token FROM subjects WHERE id = ?", path_);
    find.Bind(1, id);
    if (!find.Step() || !TokenMatches(find.Text(0), token)) {
      Exec("ROLLBACK");
      return false;
    }
    Statement put(db_,
                  "INSERT INTO votes (subject, question, vote, at_ms) VALUES (?, ?, ?, ?) "
                  "ON CONFLICT (subject, question) DO UPDATE SET vote = excluded.vote, "
                  "at = CURRENT_TIMESTAMP, at_ms = excluded.at_ms",
                  path_);
    put.Bind(1, id).Bind(2, question).Bind(3, vote).Bind(4, NowMs());
    put.Step();
    Exec("COMMIT");
    return true;
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

StudyDatabase::Progress StudyDatabase::Count(size_t questions) {
  std::lock_guard lock(mutex_);
  Progress p;
  Statement subjects(db_, "SELECT COUNT(*) FROM subjects", path_);
  if (subjects.Step()) p.subjects = subjects.Int(0);
  Statement votes(db_, "SELECT COUNT(*) FROM votes", path_);
  if (votes.Step()) p.votes = votes.Int(0);
  Statement finished(
      db_, "SELECT COUNT(*) FROM (SELECT subject FROM votes GROUP BY subject HAVING COUNT(*) >= ?)",
      path_);
  finished.Bind(1, int(questions));
  if (finished.Step()) p.finished = finished.Int(0);
  return p;
}

std::map<std::string, std::map<int, int>> StudyDatabase::AllVotes() {
  std::lock_guard lock(mutex_);
  std::map<std::string, std::map<int, int>> all;
  Statement subjects(db_, "SELECT id FROM subjects", path_);
  while (subjects.Step()) all[subjects.Text(0)];
  Statement votes(db_, "SELECT subject, question, vote FROM votes", path_);
  while (votes.Step()) all[votes.Text(0)][votes.Int(1)] = votes.Int(2);
  return all;
}

std::vector<StudyDatabase::StoredVote> StudyDatabase::LongVotes() {
  std::lock_guard lock(mutex_);
  std::vector<StoredVote> out;
  Statement rows(db_,
                 "SELECT v.subject, v.question, v.vote, v.at, v.at_ms, s.started, s.started_ms, "
                 "s.question_order, s.consent_ms, s.sides FROM votes v JOIN subjects s ON s.id = "
                 "v.subject "
                 "ORDER BY v.subject, v.question",
                 path_);
  while (rows.Step()) {
    StoredVote v;
    v.subject = rows.Text(0), v.question = rows.Int(1), v.vote = rows.Int(2);
    v.answered = rows.Text(3), v.answered_ms = rows.Int64(4);
    v.started = rows.Text(5), v.started_ms = rows.Int64(6);
    const std::vector<int> order = SplitOrder(rows.Text(7));
    const auto at = std::find(order.begin(), order.end(), v.question);
    v.position = at == order.end() ? 0 : int(at - order.begin()) + 1;
    v.consent_ms = rows.Int64(8);
    const std::vector<bool> swapped = SplitSides(rows.Text(9));
    if (v.position && swapped.size() == order.size()) v.swapped = swapped[size_t(v.position - 1)];
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<StudyDatabase::StoredSubject> StudyDatabase::Subjects() {
  std::lock_guard lock(mutex_);
  std::vector<StoredSubject> out;
  Statement rows(db_,
                 "SELECT s.id, s.started, s.consent_ms, s.answers, (SELECT COUNT(*) FROM votes v "
                 "WHERE v.subject = s.id) FROM subjects s ORDER BY s.id",
                 path_);
  while (rows.Step()) {
    StoredSubject s;
    s.id = rows.Text(0), s.started = rows.Text(1), s.consent_ms = rows.Int64(2);
    s.answers = rows.Text(3), s.votes = rows.Int(4);
    out.push_back(std::move(s));
  }
  return out;
}

std::string VotesToWideCsv(const std::map<std::string, std::map<int, int>>& votes,
                           const std::vector<int>& questions) {
  std::string out = "subject";
  for (int q : questions) out += ",q" + std::to_string(q);
  out += "\n";
  for (const auto& [subject, answers] : votes) {
    out += CsvField(subject);
    for (int q : questions) {
      out += ",";
      const auto it = answers.find(q);
      if (it != answers.end()) out += std::to_string(it->second);
    }
    out += "\n";
  }
  return out;
}

}  // namespace campelo
