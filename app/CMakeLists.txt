# app/: the one `campelo` executable, and the path-based jobs it drives (app/jobs/: load files,
# call the libraries' in-memory entry points, write files). Subcommands parse flags into
# options structs and call one job or library function each. Built at build/campelo.
add_library(campelo_jobs jobs/batch_job.cpp jobs/bench.cpp jobs/match_job.cpp jobs/render_job.cpp
  jobs/study_build.cpp jobs/tune_session.cpp)
target_link_libraries(campelo_jobs PUBLIC campelo_evaluate campelo_render campelo_core
  PRIVATE campelo_warnings TBB::tbb opencv_core opencv_imgproc)
if(CAMPELO_FUZZ)
  return()  # the harnesses need the jobs, not the executable (nor Qt)
endif()

add_executable(campelo main.cpp cli_parse.cpp info_command.cpp render_command.cpp
  survey_command.cpp bench_command.cpp calibrate_command.cpp evaluate_command.cpp
  tune_command.cpp tune_window.cpp export_command.cpp batch_command.cpp study_commands.cpp
  ${PROJECT_SOURCE_DIR}/core/large_pages.cpp)
target_link_libraries(campelo PRIVATE campelo_warnings campelo_jobs campelo_render campelo_survey
  campelo_calibrate campelo_evaluate campelo_notebooks_export CLI11::CLI11 opencv_imgproc)
# The tuning window's highgui (Qt, OpenGL, X11) in a module opened with the window
# (app/highgui_module.h).
add_library(campelo_window MODULE highgui_module.cpp)
set_target_properties(campelo_window PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CAMPELO_MODULE_BUILD_DIR})
target_include_directories(campelo_window PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(campelo_window PRIVATE campelo_warnings opencv_highgui)
add_dependencies(campelo campelo_window)
set_target_properties(campelo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
