# survey/: the questionnaire analysis of the paper's §4 (Tables 3–6) and beyond.
add_library(campelo_survey reliability.cpp survey_data.cpp survey_format.cpp survey_plots.cpp votes_reader.cpp
  survey_api.cpp survey_report.cpp choice_analysis.cpp study_db.cpp study_order.cpp
  study_fields.cpp study_server.cpp connection_deadline.cpp)
# Running a study: the votes in SQLite, the pages served with cpp-httplib (Debian packages).
target_link_libraries(campelo_survey PUBLIC campelo_core
  PRIVATE campelo_warnings SQLite::SQLite3 PkgConfig::HTTPLIB)
