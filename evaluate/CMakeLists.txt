# Placeholder target: the evaluate library is specified by its own issue and builds on render/.
add_library(campelo_evaluate INTERFACE)
target_link_libraries(campelo_evaluate INTERFACE campelo_render)
