# calibrate/: fits the style from an artwork scan (paper §3.3.1, §3.4.1, §3.5.1).
add_library(campelo_calibrate guides.cpp light_accuracy.cpp light_fit.cpp line_calibration.cpp
  media_calibration.cpp scan_image.cpp svg_guides.cpp tone_calibration.cpp calibrate_report.cpp
  fit_api.cpp style_fit.cpp)
target_link_libraries(campelo_calibrate PUBLIC campelo_render campelo_core opencv_core opencv_imgproc
  PRIVATE campelo_warnings Ceres::ceres)
