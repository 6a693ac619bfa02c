// survey/ (paper §4): golden values from R's psych and stats packages, the paper's published
// tables reproduced and audited, edge cases, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "core/error.h"
#include "core/stats.h"
#include "survey/reliability.h"
#include "survey/survey_report.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

using nlohmann::json;

SurveyOptions SharedOptions() {
  SurveyOptions o;
  o.votes_path = testing::SharedPath("data/survey/votes.csv");
  o.questions_path = testing::SharedPath("data/survey/questions.csv");
  o.published_path = testing::SharedPath("data/survey/published_tables.csv");
  o.published_subjects_path = testing::SharedPath("data/survey/published_subject_means.csv");
  o.bootstrap_resamples = 2000;
  return o;
}

TEST(SurveyStats, DistributionsMatchKnownValues) {
  EXPECT_NEAR(stats::StudentTQuantile(0.975, 19), 2.093024054, 1e-7);
  EXPECT_NEAR(stats::StudentTQuantile(0.975, 1), 12.70620474, 1e-6);
  EXPECT_NEAR(stats::ChiSquareSurvival(3.841458821, 1), 0.05, 1e-8);
  EXPECT_NEAR(stats::ChiSquareSurvival(40.11327207, 27), 0.05, 1e-8);
  EXPECT_NEAR(stats::FSurvival(4.351243, 1, 20), 0.05, 1e-6);
  EXPECT_EQ(stats::Ranks({3, 1, 3, 2}), (std::vector<double>{3.5, 1, 3.5, 2}));
}

TEST(Survey, MatchesRGoldenValues) {
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  std::ifstream in(std::string(CAMPELO_GOLDEN_DIR) + "/survey_r.json");
  const json golden = json::parse(in);
  const SurveyReport r = AnalyzeSurvey(SharedOptions());
  ASSERT_EQ(r.questions.size(), golden["questions"].size());
  for (size_t j = 0; j < r.questions.size(); ++j) {
    const json& g = golden["questions"][j];
    const QuestionResult& q = r.questions[j];
    EXPECT_EQ(q.n, g["n"].get<size_t>());
    EXPECT_NEAR(q.mean, g["mean"].get<double>(), 1e-8);
    EXPECT_NEAR(q.sd, g["sd"].get<double>(), 1e-8);
    EXPECT_NEAR(q.ci95_low, g["ci95_low"].get<double>(), 1e-6) << "question " << q.question;
    EXPECT_NEAR(q.ci95_high, g["ci95_high"].get<double>(), 1e-6) << "question " << q.question;
  }
  EXPECT_EQ(r.reliability.complete_subjects, golden["complete_subjects"].get<size_t>());
  EXPECT_NEAR(r.reliability.cronbach_alpha, golden["cronbach_alpha"].get<double>(), 1e-8);
  for (const char* name : {"ICC1", "ICC2", "ICC3", "ICC1k", "ICC2k", "ICC3k"}) {
    EXPECT_NEAR(r.reliability.icc.at(name).value, golden["icc"][name].get<double>(), 1e-8) << name;
  }
  EXPECT_NEAR(r.reliability.friedman.statistic, golden["friedman"]["statistic"].get<double>(),
              1e-6);
  EXPECT_NEAR(r.reliability.friedman.p, golden["friedman"]["p"].get<double>(), 1e-15);
  EXPECT_EQ(r.reliability.friedman.df, golden["friedman"]["df"].get<double>());
}

TEST(Survey, ReproducesTable6AndAuditsThePaper) {
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  const SurveyReport r = AnalyzeSurvey(SharedOptions());
  EXPECT_EQ(r.audit["published_class_reproduced"].get<int>(), 28);
  EXPECT_FALSE(r.audit["text_counts_match_table"].get<bool>());
  EXPECT_EQ(r.audit["table_counts"]["x"].get<int>(), 17);
  EXPECT_EQ(r.audit["table_counts"]["xx"].get<int>(), 5);
  EXPECT_EQ(r.audit["table_counts"]["x-"].get<int>(), 5);
  EXPECT_EQ(r.audit["table_counts"]["n"].get<int>(), 1);
  EXPECT_GT(r.audit["mean_differences"].size(), 0u);
  EXPECT_GT(r.audit["expected_row_disagreements"].size(), 0u);
  // Q5 vs Q11: the paper's 0.75 difference of averages.
  EXPECT_NEAR(r.reliability.control_mean_difference, 0.75, 1e-9);
  // Every question has a class and a code; boundaries as Table 6 states them.
  for (const QuestionResult& q : r.questions) {
    EXPECT_FALSE(q.cls.empty());
    EXPECT_FALSE(q.code.empty());
  }
}

TEST(Survey, ClassBoundariesAndTies) {
  EXPECT_EQ(Classify(6.0, 4.5, 6.0), "M");
  EXPECT_EQ(Classify(6.0000001, 4.5, 6.0), "H");
  EXPECT_EQ(Classify(4.5, 4.5, 6.0), "M");
  EXPECT_EQ(Classify(4.4999999, 4.5, 6.0), "L");
  const RuleTable rules = RuleTable::Default();
  EXPECT_EQ(rules.Code("H", "H"), "x");
  EXPECT_EQ(rules.Code("MH", "M"), "x");
  EXPECT_EQ(rules.Code("M", "H"), "xx");
  EXPECT_EQ(rules.Code("H", "M"), "x-");
  EXPECT_EQ(rules.Code("H", "L"), "n");
}

class SurveyEdgeCases : public ::testing::Test {
 protected:
  SurveyReport Run(const std::string& votes, int questions = 3) {
    testing::WriteFile(dir_.File("v.csv"), votes);
    std::string q = "question,characteristic,expected\n";
    for (int i = 1; i <= questions; ++i) q += std::to_string(i) + ",lines,M\n";
    testing::WriteFile(dir_.File("q.csv"), q);
    SurveyOptions o;
    o.votes_path = dir_.File("v.csv");
    o.questions_path = dir_.File("q.csv");
    o.bootstrap_resamples = 500;
    return AnalyzeSurvey(o);
  }
  std::string ErrorOf(const std::string& votes) {
    try {
      Run(votes);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  testing::TempDir dir_;
};

TEST_F(SurveyEdgeCases, OneSubject) {
  const SurveyReport r = Run("subject,q1,q2,q3\nA,5,6,7\n");
  EXPECT_EQ(r.questions[0].n, 1u);
  EXPECT_EQ(r.questions[0].sd, 0.0);
  EXPECT_TRUE(r.questions[0].undetermined);
  EXPECT_EQ(r.reliability.complete_subjects, 1u);
  EXPECT_TRUE(std::isnan(r.reliability.cronbach_alpha));
  EXPECT_NO_THROW(ReportToJson(r).dump());
}

TEST_F(SurveyEdgeCases, ConstantQuestionBlankColumnAndThresholdTies) {
  const SurveyReport r = Run("subject,q1,q2,q3\nA,6,,4\nB,6,,5\nC,6,,5\n");
  EXPECT_EQ(r.questions[0].sd, 0.0);
  EXPECT_EQ(r.questions[0].ci95_low, 6.0);
  EXPECT_EQ(r.questions[0].ci95_high, 6.0);
  EXPECT_EQ(r.questions[0].cls, "M");  // a tie at the upper threshold is M (H is > 6)
  EXPECT_FALSE(r.questions[0].undetermined);
  EXPECT_EQ(r.questions[1].n, 0u);  // all blank
  EXPECT_TRUE(r.questions[1].cls.empty());
  EXPECT_EQ(r.reliability.complete_subjects, 0u);
  EXPECT_NO_THROW(ReportToMarkdown(r));
  EXPECT_TRUE(ReportToJson(r)["questions"][1]["mean"].is_null());
  // No subject answered every question: the Friedman test is not computable (it printed p 0).
  EXPECT_TRUE(std::isnan(r.reliability.friedman.p));
  EXPECT_TRUE(ReportToJson(r)["reliability"]["friedman"]["p"].is_null());
  EXPECT_NE(ReportToMarkdown(r).find("Friedman: not computable"), std::string::npos);
}

TEST_F(SurveyEdgeCases, FriedmanOfTiedBlocksIsNotComputable) {
  const SurveyReport r = Run("subject,q1,q2,q3\nA,5,5,5\nB,7,7,7\n");
  EXPECT_EQ(r.reliability.complete_subjects, 2u);
  EXPECT_TRUE(std::isnan(r.reliability.friedman.statistic));
  EXPECT_TRUE(std::isnan(r.reliability.friedman.p));
  EXPECT_EQ(r.reliability.friedman.df, 2.0);
}

TEST_F(SurveyEdgeCases, BootstrapIsSeededAndCoversTheMean) {
  const std::vector<double> x = {3, 5, 6, 6, 7, 8, 4, 5};
  const auto a = stats::BootstrapMeanInterval(x, 0.95, 4000, 7),
             b = stats::BootstrapMeanInterval(x, 0.95, 4000, 7);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_LT(a.low, stats::Mean(x));
  EXPECT_GT(a.high, stats::Mean(x));
}

TEST_F(SurveyEdgeCases, BadVotesNameRowAndColumn) {
  EXPECT_NE(ErrorOf("subject,q1,q2,q3\nA,5,11,7\n")
                .find("line 2 (row 1), column 'q2': vote 11 is outside 0..10"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf("subject,q1,q2,q3\nA,5,6.5,7\n").find("column 'q2': vote '6.5' is not an integer"),
      std::string::npos);
  EXPECT_NE(ErrorOf("subject,q1,q2,q3\nA,5,6,7\nA,1,2,3\n").find("duplicate subject 'A'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("subject,q1,q2,q9\nA,5,6,7\n").find("question 9: unknown question"),
            std::string::npos);
  EXPECT_NE(ErrorOf("subject,q1,q2,q3\nA,5,6\n").find("line 2: 3 fields, but the header has 4"),
            std::string::npos);
  EXPECT_NE(ErrorOf("subject,colour,size\nA,5,6\n").find("no column is a question"),
            std::string::npos);
  EXPECT_NE(ErrorOf("subject,q1,Q1\nA,5,6\n").find("question 1 has two columns"),
            std::string::npos);
}

// The layouts people export: a form tool's (Timestamp first, the questions' texts as headers),
// long format, another scale, no questions file, no expected levels, a control pair that the
// survey does not have.
class SurveyLayouts : public ::testing::Test {
 protected:
  SurveyReport Run(const std::string& votes, SurveyOptions o, const std::string& questions = "") {
    testing::WriteFile(dir_.File("v.csv"), votes);
    o.votes_path = dir_.File("v.csv");
    if (!questions.empty()) {
      testing::WriteFile(dir_.File("q.csv"), questions);
      o.questions_path = dir_.File("q.csv");
    }
    o.bootstrap_resamples = 200;
    return AnalyzeSurvey(o);
  }
  testing::TempDir dir_;
};

TEST_F(SurveyLayouts, AFormExportWithATimestampAndTheQuestionTextsAsHeaders) {
  const std::string questions =
      "question,characteristic,expected,text\n1,lines,H,\"How alike are the lines?\"\n"
      "2,illumination,M,\"How alike is the light, overall?\"\n";
  std::vector<std::string> warnings;
  const WarningSink previous = SetWarningSink([&](const std::string& w) { warnings.push_back(w); });
  const SurveyReport r =
      Run("Timestamp,subject,\"How alike is the light, overall?\",How alike are the lines?\n"
          "2026/12/01 10:00,ana,4,8\n2026/12/01 10:05,rui,6,9\n",
          SurveyOptions{}, questions);
  SetWarningSink(previous);
  ASSERT_EQ(r.questions.size(), 2u);
  EXPECT_EQ(r.votes.questions, (std::vector<int>{2, 1}));  // by the header's text
  EXPECT_DOUBLE_EQ(r.questions[0].mean, 5.0);              // question 2
  EXPECT_DOUBLE_EQ(r.questions[1].mean, 8.5);              // question 1
  EXPECT_EQ(r.votes.ignored_columns, (std::vector<std::string>{"Timestamp"}));
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].find("ignored column 'Timestamp'"), std::string::npos);
  // Form headers that start with the number count too: "Q1. …", "Question 2".
  const SurveyReport numbered =
      Run("Timestamp,subject,Q1. the lines,Question 2\nt,ana,4,8\n", SurveyOptions{});
  EXPECT_EQ(numbered.votes.questions, (std::vector<int>{1, 2}));
}

TEST_F(SurveyLayouts, LongFormatGivesTheSameReportAsWide) {
  const SurveyReport wide = Run("subject,q1,q2\nana,4,8\nrui,6,\nzé,7,9\n", SurveyOptions{});
  const SurveyReport long_ =
      Run("subject,question,vote\nana,1,4\nana,q2,8\nrui,1,6\nzé,2,9\nzé,1,7\n", SurveyOptions{});
  EXPECT_EQ(long_.votes.subjects, wide.votes.subjects);
  EXPECT_EQ(long_.votes.questions, wide.votes.questions);
  EXPECT_EQ(long_.votes.votes, wide.votes.votes);
  EXPECT_DOUBLE_EQ(long_.questions[1].mean, wide.questions[1].mean);
  // A second vote by one subject on one question is an error naming its line.
  testing::WriteFile(dir_.File("dup.csv"), "subject,question,vote\nana,1,4\nana,1,5\n");
  try {
    LoadVotes(dir_.File("dup.csv"));
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("already voted on question 1"), std::string::npos);
  }
  // Columns mapped by --columns: other names, or by position.
  SurveyOptions mapped;
  mapped.read.layout = VoteLayout::kLong;
  mapped.read.columns = {{"subject", "who"}, {"question", "#3"}, {"vote", "score"}};
  const SurveyReport m = Run("who,score,item\nana,4,1\nana,8,2\nrui,6,1\nzé,9,2\nzé,7,1\n", mapped);
  EXPECT_EQ(m.votes.votes, wide.votes.votes);
}

TEST_F(SurveyLayouts, AnotherScaleNoQuestionsFileAndNoExpectedLevels) {
  SurveyOptions o;
  o.read.scale = {1, 7};
  std::tie(o.low, o.high) = DefaultThresholds(o.read.scale);
  EXPECT_DOUBLE_EQ(o.low, 1 + 0.45 * 6);
  EXPECT_DOUBLE_EQ(o.high, 1 + 0.6 * 6);
  const SurveyReport r = Run("subject,q1,q2\nana,7,1\nrui,6,2\nzé,7,1\n", o);
  EXPECT_EQ(r.questions[0].cls, "H");
  EXPECT_EQ(r.questions[1].cls, "L");
  EXPECT_TRUE(r.questions[0].code.empty());  // no expected level: no code, nothing counted
  EXPECT_EQ(r.counts.at("x") + r.counts.at("xx") + r.counts.at("x-") + r.counts.at("n"), 0);
  EXPECT_EQ(ReportToJson(r)["scale"], nlohmann::json({1, 7}));
  // 0 is outside 1..7.
  testing::WriteFile(dir_.File("zero.csv"), "subject,q1\nana,0\n");
  VoteReadOptions read;
  read.scale = {1, 7};
  try {
    LoadVotes(dir_.File("zero.csv"), read);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vote 0 is outside 1..7"), std::string::npos);
  }
  // A questions file with a blank expected level is statistics only for that question.
  const SurveyReport partial =
      Run("subject,q1,q2\nana,7,1\nrui,6,2\n", SurveyOptions{}, "question,expected\n1,H\n2,\n");
  EXPECT_EQ(partial.questions[0].code, "x");
  EXPECT_TRUE(partial.questions[1].code.empty());
}

// Thresholds and codes on four scales against a table worked by hand: the paper's 4.5 and 6
// on 0..10 are 45% and 60% of the way up any scale; a question whose votes are all the top is
// H, all the bottom L, the middle value M; expected M, MH, H give xx, x, n.
TEST_F(SurveyLayouts, ThresholdsAndCodesOnEveryScale) {
  struct Case {
    VoteScale scale;
    double low, high;  // worked by hand
    int middle;        // a vote between them
  };
  for (const Case& c : {Case{{0, 10}, 4.5, 6.0, 5}, Case{{1, 5}, 2.8, 3.4, 3},
                        Case{{1, 7}, 3.7, 4.6, 4}, Case{{-3, 3}, -0.3, 0.6, 0}}) {
    SCOPED_TRACE(c.scale.Text());
    SurveyOptions o;
    o.read.scale = c.scale;
    std::tie(o.low, o.high) = DefaultThresholds(c.scale);
    EXPECT_NEAR(o.low, c.low, 1e-12);
    EXPECT_NEAR(o.high, c.high, 1e-12);
    const std::string hi = std::to_string(c.scale.hi), lo = std::to_string(c.scale.lo),
                      mid = std::to_string(c.middle);
    const SurveyReport r = Run("subject,q1,q2,q3\nana," + hi + "," + mid + "," + lo + "\nrui," +
                                   hi + "," + mid + "," + lo + "\n",
                               o, "question,expected\n1,M\n2,MH\n3,H\n");
    ASSERT_EQ(r.questions.size(), 3u);
    EXPECT_EQ(r.questions[0].cls, "H");
    EXPECT_EQ(r.questions[1].cls, "M");
    EXPECT_EQ(r.questions[2].cls, "L");
    EXPECT_EQ(r.questions[0].code, "xx");
    EXPECT_EQ(r.questions[1].code, "x");
    EXPECT_EQ(r.questions[2].code, "n");
    EXPECT_NE(ReportToMarkdown(r).find("Votes " + c.scale.Text()), std::string::npos);
  }
}

// No scale said: a 1..7 export is refused with its range, never read on 0..10; votes that reach
// 10 (the paper's lie in 2..10) are read on 0..10.
TEST_F(SurveyLayouts, WithoutAScaleNothingIsInferredSilently) {
  SurveyOptions o;
  o.read.scale_assumed = true;
  try {
    Run("subject,q1,q2\nana,7,1\nrui,6,2\nze,5,3\n", o);
    ADD_FAILURE() << "a 1..7 export was read on 0..10";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("v.csv"), std::string::npos) << what;
    EXPECT_NE(what.find("the votes lie in 1..7 and no scale was given: give --scale 1..7"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("--scale 0..10"), std::string::npos) << what;
  }
  try {
    Run("subject,q1\nana,-3\nrui,3\n", o);
    ADD_FAILURE() << "votes below 0 were read on 0..10";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vote -3 is outside 0..10 (no --scale was given"),
              std::string::npos)
        << e.what();
  }
  const SurveyReport r = Run("subject,q1,q2\nana,10,2\nrui,8,4\n", o);
  EXPECT_EQ(r.votes.scale, (VoteScale{0, 10}));
  EXPECT_EQ(r.questions[0].cls, "H");
}

// A study's questions.csv (as `study build` writes it) carries its scale, the words at its ends
// and its control; the report takes them when the command line did not say, and a questions
// file that contradicts itself is refused naming the cell.
TEST_F(SurveyLayouts, AStudysQuestionsFileCarriesItsScaleAndControl) {
  const std::string questions =
      "question,expected,repeats,scale,low_label,high_label\n1,M,,1..7,no,yes\n2,M,,1..7,no,"
      "yes\n3,M,1,1..7,no,yes\n";
  SurveyOptions o;
  o.read.scale_assumed = true, o.thresholds_given = false, o.control_given = false;
  const SurveyReport r = Run("subject,q1,q2,q3\nana,7,4,6\nrui,6,4,7\n", o, questions);
  EXPECT_EQ(r.votes.scale, (VoteScale{1, 7}));
  EXPECT_NEAR(r.options.low, 3.7, 1e-12);
  EXPECT_NEAR(r.options.high, 4.6, 1e-12);
  ASSERT_TRUE(r.options.control_pair);
  EXPECT_EQ(*r.options.control_pair, (std::pair{1, 3}));
  EXPECT_EQ(r.reliability.control_pairs, 2u);
  // Said on the command line, the scale and control win.
  SurveyOptions said;
  said.read.scale = {0, 10}, said.control_pair.reset();
  const SurveyReport s = Run("subject,q1,q2,q3\nana,7,4,6\nrui,6,4,7\n", said, questions);
  EXPECT_EQ(s.votes.scale, (VoteScale{0, 10}));
  EXPECT_FALSE(s.options.control_pair);
  auto refused = [&](const std::string& bad, const std::string& says) {
    testing::WriteFile(dir_.File("bad_q.csv"), bad);
    try {
      LoadQuestionTable(dir_.File("bad_q.csv"));
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused("question,scale\n1,7..1\n", "column 'scale': '7..1' is not LO..HI");
  refused("question,scale\n1,1..7\n2,0..10\n", "a study has one scale");
  refused("question,repeats\n1,\n2,9\n", "question 2 repeats question 9");
}

TEST_F(SurveyLayouts, AControlPairTheSurveyDoesNotHaveIsLeftOutWithANote) {
  const SurveyReport r =
      Run("subject,q1,q2,q3,q4,q5\nana,7,1,3,4,5\nrui,6,2,3,4,5\n", SurveyOptions{});
  EXPECT_EQ(r.reliability.control_pairs, 0u);
  EXPECT_NE(r.reliability.control_note.find("Q11 is not in this survey"), std::string::npos);
  const std::string md = ReportToMarkdown(r);
  EXPECT_EQ(md.find("p 0.0000"), std::string::npos);
  EXPECT_NE(md.find("left out"), std::string::npos);
  EXPECT_TRUE(ReportToJson(r)["reliability"]["control_pair"].contains("note"));
  SurveyOptions pair;
  pair.control_pair = std::pair{1, 2};
  const SurveyReport p = Run("subject,q1,q2\nana,7,1\nrui,6,2\nzé,5,5\n", pair);
  EXPECT_EQ(p.reliability.control_pairs, 3u);
  EXPECT_EQ(p.reliability.control_inconsistent, 2u);  // differences 6 and 4 ≥ 3
}

TEST(SurveyPublished, ADuplicatedRowIsAnError) {
  testing::TempDir dir;
  const std::string header =
      "question,average_table4,average_table6,classification_table6,expected_table6,"
      "target_reached_table6,expected_tables1_2\n";
  testing::WriteFile(dir.File("p.csv"), header + "1,6.85,6.85,H,H,x,H\n1,6.85,6.85,H,H,x,H\n");
  try {
    LoadPublished(dir.File("p.csv"));
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("question 1 appears twice"), std::string::npos);
  }
  testing::WriteFile(dir.File("s.csv"), "subject,mean\nS1,5\nS1,6\n");
  EXPECT_THROW(LoadPublishedSubjectMeans(dir.File("s.csv")), InputError);
}

// A question number too large for any survey (2e112 does not fit an int; the fuzzer's find),
// fractional or below 1 is an error naming the file and the cell.
TEST(SurveyPublished, AQuestionNumberOutOfRangeIsAnError) {
  testing::TempDir dir;
  const std::string header =
      "question,average_table4,average_table6,classification_table6,expected_table6,"
      "target_reached_table6,expected_tables1_2\n";
  for (const char* q : {"2e112", "1.5", "0", "-3"}) {
    testing::WriteFile(dir.File("p.csv"), header + q + ",6.85,6.85,H,H,x,H\n");
    try {
      LoadPublished(dir.File("p.csv"));
      ADD_FAILURE() << q;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("p.csv"), std::string::npos) << what;
      EXPECT_NE(what.find("is not a question number"), std::string::npos) << what;
    }
  }
}

TEST(SurveyReliability, KnownSmallCase) {
  // Two raters in perfect agreement: every ICC is 1 and alpha is 1.
  const Matrix y = {{1, 1}, {2, 2}, {3, 3}, {5, 5}};
  for (const auto& [name, v] : IntraclassCorrelations(y)) EXPECT_NEAR(v.value, 1.0, 1e-12) << name;
  EXPECT_NEAR(CronbachAlpha(y), 1.0, 1e-12);
}

}  // namespace
}  // namespace campelo

namespace campelo {
namespace {

// The report's figures size themselves to what they show: at 3, 7, 28 and 80 questions, with 4
// and 12 subjects, every pixel the PNG inks (read back from a canvas padded all round, so a
// title or legend running off the figure would be seen) lies inside it, 2 px from its edges.
TEST(SurveyPlots, NoTextOrLegendOutsideTheCanvasAt3To80Questions) {
  for (const int questions : {3, 7, 28, 80})
    for (const int subjects : {4, 12}) {
      SurveyInputs in;
      in.votes.scale = VoteScale{1, 7};
      std::mt19937 rng(uint32_t(questions * 100 + subjects));
      for (int q = 1; q <= questions; ++q) in.votes.questions.push_back(q);
      for (int s = 0; s < subjects; ++s) {
        in.votes.subjects.push_back("subject_" + std::to_string(s));
        std::vector<std::optional<int>> row;
        for (int q = 0; q < questions; ++q) row.push_back(1 + int(rng() % 7));
        in.votes.votes.push_back(row);
      }
      SurveyOptions o;
      o.control_pair.reset();
      o.bootstrap_resamples = 100;
      std::tie(o.low, o.high) = DefaultThresholds(in.votes.scale);
      const SurveyReport r = AnalyzeSurvey(in, o);
      for (const auto& [name, plot] :
           {std::pair{"question means", QuestionMeansPlot(r)}, {"heatmap", VotesHeatmap(r)}}) {
        const PlotBounds ink = plot.RenderedInkBounds();
        SCOPED_TRACE(std::string(name) + " of " + std::to_string(questions) + " questions, " +
                     std::to_string(subjects) + " subjects: canvas " +
                     std::to_string(plot.width()) + "×" + std::to_string(plot.height()));
        EXPECT_GE(ink.x0, 2);
        EXPECT_GE(ink.y0, 2);
        EXPECT_LE(ink.x1, plot.width() - 2);
        EXPECT_LE(ink.y1, plot.height() - 2);
        // Something was drawn, across most of the figure.
        EXPECT_GT(ink.x1 - ink.x0, 0.8f * plot.width() - 20);
      }
    }
}

}  // namespace
}  // namespace campelo

namespace campelo {
namespace {

// A subject's name comes from the user's file: in the report's CSVs it cannot run as a
// spreadsheet formula, and in report.md it cannot split a table row.
TEST(SurveyReportFolder, ASubjectNamedLikeAFormulaOrWithABarIsWrittenSafely) {
  SurveyInputs in;
  in.votes.scale = VoteScale{0, 10};
  in.votes.questions = {1, 2};
  in.votes.subjects = {"=cmd|calc", "plain", "@SUM(A1)"};
  in.votes.votes = {{7, 5}, {6, 4}, {3, 8}};
  SurveyOptions o;
  o.control_pair.reset();
  o.bootstrap_resamples = 100;
  const SurveyReport r = AnalyzeSurvey(in, o);
  const testing::TempDir dir;
  WriteSurveyReportDir(r, dir.File("report"));
  auto read = [&](const char* name) {
    std::ifstream f(dir.File("report") + "/" + name);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  const std::string subjects = read("subjects.csv"), votes = read("votes.csv");
  EXPECT_NE(subjects.find("\n'=cmd|calc,"), std::string::npos) << subjects;
  EXPECT_NE(subjects.find("\n'@SUM(A1),"), std::string::npos) << subjects;
  EXPECT_NE(subjects.find("\nplain,"), std::string::npos) << subjects;
  EXPECT_NE(votes.find("\n'=cmd|calc,7,5\n"), std::string::npos) << votes;
  const std::string md = read("report.md");
  std::istringstream lines(md);
  int rows = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.find("calc") == std::string::npos) continue;
    ++rows;
    EXPECT_NE(line.find("=cmd\\|calc"), std::string::npos) << line;
    // Six columns: seven bars that are not escaped.
    int bars = 0;
    for (size_t i = 0; i < line.size(); ++i)
      bars += line[i] == '|' && (i == 0 || line[i - 1] != '\\');
    EXPECT_EQ(bars, 7) << line;
  }
  EXPECT_EQ(rows, 1);
}

}  // namespace
}  // namespace campelo
