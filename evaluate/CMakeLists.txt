# evaluate/: style profiles of drawings and renders, and scores between them (paper §3.2, §3.6,
# §4).
add_library(campelo_evaluate deception.cpp drawing_controls.cpp drawing_features.cpp drawing_judge.cpp evaluate_api.cpp evaluate_job.cpp forced_choice.cpp match_report.cpp profile_score.cpp style_match.cpp
  style_profile.cpp)
target_link_libraries(campelo_evaluate PUBLIC campelo_calibrate campelo_core opencv_core opencv_imgproc
  PRIVATE NLopt::nlopt
  PRIVATE campelo_warnings)

# The shipped drawing judge (evaluate/drawing_judge.h), trained by `campelo evaluate train-judge`
# and compiled in as a string so that the library needs no data file at run time.
set(CAMPELO_JUDGE_MODEL ${CMAKE_CURRENT_SOURCE_DIR}/drawing_judge_model.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CAMPELO_JUDGE_MODEL})
file(READ ${CAMPELO_JUDGE_MODEL} CAMPELO_JUDGE_JSON)
file(WRITE ${PROJECT_BINARY_DIR}/generated/evaluate/drawing_judge_model.inc.new
  "R\"campelo_judge(${CAMPELO_JUDGE_JSON})campelo_judge\"\n")
configure_file(${PROJECT_BINARY_DIR}/generated/evaluate/drawing_judge_model.inc.new
  ${PROJECT_BINARY_DIR}/generated/evaluate/drawing_judge_model.inc COPYONLY)
