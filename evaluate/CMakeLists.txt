# evaluate/: the crop-comparison scorer (paper §3.2, §3.6, §4).
add_library(campelo_evaluate crop_features.cpp crop_score.cpp evaluate_job.cpp)
target_link_libraries(campelo_evaluate PUBLIC campelo_calibrate campelo_core ${OpenCV_LIBS}
  PRIVATE campelo_warnings)
