# util/: the bottom layer, depending on nothing but the standard library: the vocabulary every
# layer shares (an agent's health, as the agent reports it and the wire carries it) and the
# deterministic random-number generator every model draws from; base64.
add_library(swima_util INTERFACE)
target_include_directories(swima_util INTERFACE ${CMAKE_SOURCE_DIR})
