add_library(vic_sim
  simulator.cc
)
target_include_directories(vic_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vic_sim PUBLIC vic_core PRIVATE vic_warnings)
