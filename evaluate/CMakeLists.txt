# evaluate/: the crop-comparison scorer (paper §3.2, §3.6, §4).
add_library(campelo_evaluate crop_features.cpp crop_score.cpp evaluate_job.cpp)
target_include_directories(campelo_evaluate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(campelo_evaluate PUBLIC campelo_render campelo_calibrate ${OpenCV_LIBS})
