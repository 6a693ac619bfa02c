# Placeholder target: the survey library is specified by its own issue and builds on render/.
add_library(campelo_survey INTERFACE)
target_link_libraries(campelo_survey INTERFACE campelo_render)
