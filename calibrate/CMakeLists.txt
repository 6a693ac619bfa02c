# calibrate/: fits the style from an artwork scan (paper §3.3.1, §3.4.1, §3.5.1).
add_library(campelo_calibrate guides.cpp light_fit.cpp light_accuracy.cpp svg_guides.cpp)
target_include_directories(campelo_calibrate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(campelo_calibrate PUBLIC campelo_render campelo_survey
  PRIVATE Ceres::ceres ${OpenCV_LIBS})
