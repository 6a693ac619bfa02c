// The votes of a running study (paper §4: each subject judges every pair 0–10), kept in SQLite
// (created 0600): one row per subject (an id the subject chose, the SHA-256 of a token only they
// hold, the order their questions come in) and one per vote. WAL journal, and each vote its own
// transaction, committed before the server answers, so a crash loses no acknowledged vote; the
// vote's primary key (subject, question) makes a second answer replace the first, never duplicate
// it.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace campelo {

struct StudySubject {
  std::string id, token;
  bool created = false;    // StartSubject made this subject now
  std::vector<int> order;  // the questions in this subject's order
  // Beside `order`: true where the pair is shown the other way round (the drawing, or a choice
  // question's B, on the left). Empty for subjects of databases made before sides were kept.
  std::vector<bool> swapped;
  std::map<int, int> votes;  // question → vote (a choice question: 0 chose A, 1 chose B)
};

// What a new subject is given: the order of their questions and the side of each pair.
struct SubjectPlan {
  std::vector<int> order;
  std::vector<bool> swapped;
};

class StudyDatabase {
 public:
  // Opens (creating) the database; InputError naming the file when it is not a campelo study
  // database or cannot be opened.
  explicit StudyDatabase(const std::string& path);
  ~StudyDatabase();
  StudyDatabase(const StudyDatabase&) = delete;
  StudyDatabase& operator=(const StudyDatabase&) = delete;

  // The study a database's votes were cast against (a fingerprint of its questions and images):
  // set on first use; InputError naming the database when it holds another study's votes.
  void BindStudy(const std::string& fingerprint);
  // A subject id is 1–40 characters of [A-Za-z0-9_-]. A new subject gets a random token (kept
  // only as its SHA-256; the returned subject holds it in clear, once) and
  // plan(k), k the number of subjects who started before (the caller draws it: study_order.h
  // counterbalances the sides by k); for an existing one `created` is false and nothing else is
  // filled in (only Subject() with their token opens them). `consented`:
  // the subject agreed to the study's consent text now (its time is recorded); `answers`: their
  // answers to the study's questions about themselves, as a JSON object.
  StudySubject StartSubject(const std::string& id, const std::function<SubjectPlan(int)>& plan,
                            bool consented = false, const std::string& answers = "");
  // The subject, when the token is theirs.
  std::optional<StudySubject> Subject(const std::string& id, const std::string& token);
  // Records (or replaces) a vote in one transaction. False when the token is not the subject's.
  bool Vote(const std::string& id, const std::string& token, int question, int vote);

  struct Progress {
    int subjects = 0, finished = 0, votes = 0;
  };
  Progress Count(size_t questions);
  // Every subject's votes, by subject id (sorted).
  std::map<std::string, std::map<int, int>> AllVotes();
  // Every vote with what the database knows of it: where the question stood in the subject's
  // order (1-based; 0 unknown), when the subject started and when the vote was given (UTC text,
  // and milliseconds since the epoch where kept). By subject, then question.
  struct StoredVote {
    std::string subject;
    int question = 0, vote = 0, position = 0;
    std::optional<bool> swapped;  // the pair's sides for this subject, where kept
    std::string started, answered;
    std::optional<int64_t> started_ms, answered_ms, consent_ms;
  };
  std::vector<StoredVote> LongVotes();
  // Every subject: when they started and consented, how many votes they gave, and their answers
  // about themselves (a JSON object's text; empty where none).
  struct StoredSubject {
    std::string id, started, answers;
    std::optional<int64_t> consent_ms;
    int votes = 0;
  };
  std::vector<StoredSubject> Subjects();
  // All votes given, for a refusal to rebuild the study they were cast against.
  int VoteCount();

  static bool IsValidSubjectId(const std::string& id);

 private:
  void Exec(const char* sql);
  sqlite3* db_ = nullptr;
  std::string path_;
  std::mutex mutex_;  // one connection, serialised: SQLite's own locking covers other processes
};

// 128 random bits from the kernel as 32 hex digits: a token no one can guess.
std::string RandomToken();

// The wide CSV `survey report` reads: subject,q1..qN (every question of `questions`), blank
// where a subject did not answer. Fields are quoted as needed.
std::string VotesToWideCsv(const std::map<std::string, std::map<int, int>>& votes,
                           const std::vector<int>& questions);

}  // namespace campelo
