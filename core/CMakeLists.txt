# core/: the ground floor every library may use (errors, files, images, CSV, strict JSON,
# plots, provenance, statistics, colour, light angles, parsing, timing). Depends on no other
# campelo library.
configure_file(${PROJECT_SOURCE_DIR}/include/campelo/version.h.in
  ${PROJECT_BINARY_DIR}/generated/campelo/version.h @ONLY)
add_library(campelo_core
  csv.cpp error.cpp file_util.cpp temp_cleanup.cpp format.cpp image.cpp image_codec.cpp jpeg_markers.cpp json_reader.cpp light_angles.cpp
  mapped_file.cpp module_loader.cpp
  limits.cpp mat_image.cpp memory_stats.cpp parse.cpp plot_canvas.cpp provenance.cpp sha256.cpp stats.cpp thinning.cpp utf8.cpp)
# In the tree every library sees the internal headers ("core/error.h") and the public tier
# (<campelo/image.h>); installed, only the public tier is there (include/campelo/).
target_include_directories(campelo_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated> $<INSTALL_INTERFACE:include>)
target_link_libraries(campelo_core
  PUBLIC glm::glm nlohmann_json::nlohmann_json opencv_core
  PRIVATE campelo_warnings opencv_imgproc TBB::tbb OpenSSL::Crypto ${CMAKE_DL_LIBS})

# Loadable modules (core/module_loader.h) are built into lib/campelo/ of the build tree and
# installed into lib/campelo/ of the prefix. OpenImageIO lives in one, opened on the first image
# read or write (core/image_codec.h): linked into every binary it cost each process ~130 MB and
# ~0.4 s before main().
include(GNUInstallDirs)
set(CAMPELO_MODULE_BUILD_DIR ${PROJECT_BINARY_DIR}/lib/campelo CACHE INTERNAL "")
add_library(campelo_image_io MODULE image_codec_oiio.cpp)
set_target_properties(campelo_image_io PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CAMPELO_MODULE_BUILD_DIR})
target_include_directories(campelo_image_io PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(campelo_image_io PRIVATE campelo_warnings OpenImageIO::OpenImageIO)
add_dependencies(campelo_core campelo_image_io)
target_compile_definitions(campelo_core PRIVATE
  CAMPELO_BUILD_TREE="${PROJECT_BINARY_DIR}" CAMPELO_MODULE_BUILD_DIR="${CAMPELO_MODULE_BUILD_DIR}"
  CAMPELO_MODULE_INSTALL_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/campelo")
