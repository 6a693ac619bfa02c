// `campelo survey serve STUDY_DIR --db votes.sqlite [--host H] [--port P]` and
// `campelo survey export --db votes.sqlite [--study STUDY_DIR] -o votes.csv`: running the
// questionnaire (survey/study_server.h) and handing its votes to `survey report`.
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli_parse.h"
#include "app/commands.h"
#include "app/jobs/study_build.h"
#include "core/error.h"
#include "core/file_util.h"
#include "survey/study_server.h"

namespace campelo::cli {

Action AddStudyCommands(CLI::App* survey) {
  auto serve = std::make_shared<StudyServerOptions>();
  CLI::App* s = survey->add_subcommand(
      "serve", "Run a study in the browser: one pair at a time, every vote kept in SQLite");
  s->add_option("STUDY", serve->study_dir,
                "study folder: questions.csv and pairs/q<N>_render.png, pairs/q<N>_drawing.png")
      ->required();
  s->add_option("--db", serve->db_path, "the votes database (SQLite; created when missing)")
      ->required();
  s->add_option("--host", serve->host, "address to listen on (127.0.0.1: this machine only)")
      ->capture_default_str();
  s->add_option("--port", serve->port, "port (0: any free one)")->capture_default_str();
  s->add_option("--control-gap", serve->control_gap,
                "a control question is shown at least this many questions away from the pair it "
                "repeats (less when the study is too small)")
      ->capture_default_str();
  s->add_option("--max-subjects", serve->max_subjects,
                "the most subjects the study takes (then it says it is full)")
      ->capture_default_str();
  s->add_option("--starts-per-minute", serve->starts_per_minute,
                "the most subjects one address may start in a minute")
      ->capture_default_str();
  s->add_option("--threads", serve->threads,
                "connections served at once (each slow client holds one for at most 5 s a read)")
      ->capture_default_str();
  s->add_option("--connection-deadline", serve->connection_seconds,
                "seconds a connection may stay open, whatever it does (slow clients are cut)")
      ->capture_default_str();
  s->add_option("--admin-token", serve->admin_token,
                "the admin page's token (default: a random one, printed)");

  struct ExportFlags {
    std::string db, study, output;
    bool long_layout = false, subjects = false;
  };
  auto ex = std::make_shared<ExportFlags>();
  CLI::App* e = survey->add_subcommand(
      "export", "A study database's votes as the wide CSV `survey report` reads");
  e->add_option("--db", ex->db, "the votes database")->required();
  e->add_option("--study", ex->study, "the study folder: every question a column, answered or not");
  e->add_option("-o,--output", ex->output, "the CSV (default: printed)");
  e->add_flag("--long", ex->long_layout,
              "one row per vote: subject, question, vote, position in the subject's order, "
              "started, answered, response_ms, scale (the tidy layout for R or pandas)");
  e->add_flag("--subjects", ex->subjects,
              "one row per subject: started, consent time, votes given and their answers to the "
              "study's questions about themselves");

  return [s, serve, ex]() {
    if (s->parsed()) {
      ServeStudy(*serve, [](const std::string& url, const std::string& admin) {
        std::printf("survey serve: %s (admin: %sadmin?t=%s); Ctrl-C stops, votes are kept\n",
                    url.c_str(), url.c_str(), admin.c_str());
        std::fflush(stdout);
      });
      return 0;
    }
    if (!ex->output.empty()) CheckMainOutputFile(ex->output);
    if (ex->long_layout && ex->subjects)
      throw InputError("survey export: --long and --subjects are two exports: give one");
    const std::string csv = ex->subjects      ? ExportStudySubjects(ex->db, ex->study)
                            : ex->long_layout ? ExportStudyVotesLong(ex->db, ex->study)
                                              : ExportStudyVotes(ex->db, ex->study);
    if (ex->output.empty()) {
      std::cout << csv;
    } else {
      WriteTextAtomically(ex->output, csv);
      std::cout << "wrote " << ex->output << "\n";
    }
    return 0;
  };
}

Action AddStudyBuildCommand(CLI::App& app) {
  struct Flags {
    std::string study, out;
    bool force = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* study = app.add_subcommand("study", "Make a questionnaire's material (paper §4)");
  study->require_subcommand(1);
  CLI::App* build = study->add_subcommand(
      "build", "Render and crop every pair of a study file into the folder `survey serve` runs");
  build->add_option("STUDY", f->study, "study file (JSON; README \"Running a study\")")->required();
  build->add_option("-o,--out", f->out, "the study folder to write")->required();
  build->add_flag("--force", f->force,
                  "replace an existing study folder (refused while a database served with it "
                  "holds votes)");
  return [f]() {
    const StudyBuildSummary s = BuildStudy(f->study, f->out, f->force);
    std::printf("study build: %d questions (%d controls), %d renders, %d mesh(es) loaded -> %s\n",
                s.questions, s.controls, s.renders, s.meshes_loaded, f->out.c_str());
    return 0;
  };
}

}  // namespace campelo::cli
