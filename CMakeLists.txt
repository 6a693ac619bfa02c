cmake_minimum_required(VERSION 3.22)
project(campelo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries are linked into the Python module too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Every dependency comes from Debian 12 packages (scripts/setup.sh installs them).
find_package(embree 3.13 REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc ximgproc highgui)  # ximgproc: tests only
find_package(Ceres 2.1 REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
find_package(SQLite3 3.35 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib>=0.11)

# Warnings for campelo's own code (linked PRIVATE by every target); CI builds with
# -DCAMPELO_WERROR=ON so a new warning fails the run.
option(CAMPELO_WERROR "Treat compiler warnings as errors" OFF)
add_library(campelo_warnings INTERFACE)
target_compile_options(campelo_warnings INTERFACE -Wall -Wextra -Wno-unused-parameter
  $<$<BOOL:${CAMPELO_WERROR}>:-Werror>)
# GCC 12 reports -Wrestrict and -Wmaybe-uninitialized inside libstdc++'s std::string at -O3
# (GCC bugs 105329 and 105651, false positives in the standard headers, not in this code).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(campelo_warnings INTERFACE -Wno-restrict -Wno-maybe-uninitialized)
endif()

# Fuzzing (scripts/fuzz.sh): clang's libFuzzer with AddressSanitizer and UndefinedBehavior-
# Sanitizer over every library; only the libraries and the harnesses are built.
option(CAMPELO_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang)" OFF)
if(CAMPELO_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# The whole build and test suite under AddressSanitizer + UBSan (scripts/sanitize.sh).
option(CAMPELO_SANITIZE "Build everything with AddressSanitizer and UBSan" OFF)
if(CAMPELO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

# Link-time optimisation for the release build: the per-pixel stages call small functions of
# other files (the cavity and shadow fields, the tone table, the crease normals) once per pixel,
# which only the link can inline; measured at 3-4% of the interactive frame, with renders
# byte-identical. The objects stay fat, so the installed static libraries also link without
# -flto. Not with the sanitizers or the fuzzers, whose instrumented builds are their own.
option(CAMPELO_LTO "Link-time optimisation in Release builds" ON)
if(CAMPELO_LTO AND CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT CAMPELO_FUZZ
   AND NOT CAMPELO_SANITIZE)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT campelo_ipo_supported OUTPUT campelo_ipo_output LANGUAGES CXX)
  if(campelo_ipo_supported)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      add_compile_options(-ffat-lto-objects)
    endif()
  else()
    message(STATUS "campelo: no link-time optimisation (${campelo_ipo_output})")
  endif()
endif()

# The floor plan (README "Architecture"): dependencies run downward only.
#   core ← render ← calibrate ← evaluate;  core ← survey;  core ← notebooks_export;  app uses all.
add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(calibrate)
add_subdirectory(evaluate)
add_subdirectory(survey)
add_subdirectory(notebooks_export)
if(CAMPELO_FUZZ)
  add_subdirectory(app)  # the jobs library only (tune scripts are fuzzed)
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(app)

# The public face (include/campelo/campelo.h): one target for library users.
add_library(campelo_api INTERFACE)
target_include_directories(campelo_api INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(campelo_api INTERFACE campelo_core campelo_render campelo_calibrate
  campelo_evaluate campelo_survey campelo_notebooks_export)
add_library(campelo::campelo ALIAS campelo_api)
set_target_properties(campelo_api PROPERTIES EXPORT_NAME campelo)

option(CAMPELO_PYTHON "Build the Python module (pybind11)" ON)
if(CAMPELO_PYTHON)
  add_subdirectory(python)
endif()

include(cmake/install.cmake)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
