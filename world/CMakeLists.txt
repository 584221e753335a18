# world/: the pond (Box2D), hydrodynamics, the tracker and the pollution truth; apart from the
# agents' code (it knows bodies, not firmware or sensors; sim/ couples the two).
add_library(swima_world pond.cpp hydrodynamics.cpp tracker.cpp pollution.cpp)
target_include_directories(swima_world PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(swima_world PUBLIC swima_geom swima_util box2d::box2d PRIVATE swima_warnings)
