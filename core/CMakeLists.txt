# core/: the ground floor every library may use (errors, files, images, CSV, strict JSON,
# plots, provenance, statistics, colour, light angles, parsing, timing). Depends on no other
# campelo library.
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/core/version.h @ONLY)
add_library(campelo_core
  csv.cpp error.cpp file_util.cpp format.cpp image.cpp json_reader.cpp light_angles.cpp
  mapped_file.cpp
  limits.cpp mat_image.cpp memory_stats.cpp parse.cpp plot_canvas.cpp provenance.cpp sha256.cpp stats.cpp utf8.cpp)
# Installed, the layers' headers keep their layout under include/campelo/ ("core/error.h").
target_include_directories(campelo_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include/campelo>)
target_link_libraries(campelo_core
  PUBLIC glm::glm nlohmann_json::nlohmann_json opencv_core
  PRIVATE campelo_warnings OpenImageIO::OpenImageIO opencv_imgproc OpenSSL::Crypto)
