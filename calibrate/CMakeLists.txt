# Placeholder target: the calibrate library is specified by its own issue and builds on render/.
add_library(campelo_calibrate INTERFACE)
target_link_libraries(campelo_calibrate INTERFACE campelo_render)
