add_library(vic_io
  atomic_file.cc
  plot.cc
)
target_include_directories(vic_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vic_io
  PUBLIC vic_core vic_sim yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE vic_warnings OpenSSL::Crypto)
