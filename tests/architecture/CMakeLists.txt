# The layer check over the real tree, and over a made-up tree with one upward include (so the
# check itself is seen to fail when it should).
add_test(NAME architecture.layers
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME architecture.layers_catches_upward_include
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/upward_include_test.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py)
# The README's drawing of the layers is the graph the check enforces.
add_test(NAME architecture.readme_draws_the_layers
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py --readme ${PROJECT_SOURCE_DIR}/README.md)
