# evaluate/: style profiles of drawings and renders, and scores between them (paper §3.2, §3.6,
# §4).
add_library(campelo_evaluate evaluate_job.cpp match_job.cpp match_report.cpp profile_score.cpp style_match.cpp
  style_profile.cpp)
target_link_libraries(campelo_evaluate PUBLIC campelo_calibrate campelo_core opencv_core opencv_imgproc
  PRIVATE NLopt::nlopt
  PRIVATE campelo_warnings)
