# The thin `campelo` executable: parses flags into options structs and calls one library
# function per subcommand. Built at build/campelo.
add_executable(campelo main.cpp cli_parse.cpp info_command.cpp render_command.cpp survey_command.cpp bench_command.cpp calibrate_command.cpp evaluate_command.cpp tune_command.cpp export_command.cpp)
target_link_libraries(campelo PRIVATE campelo_render campelo_survey campelo_calibrate campelo_evaluate campelo_notebooks_export CLI11::CLI11 opencv_highgui)
set_target_properties(campelo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
