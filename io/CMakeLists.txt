add_library(vic_io
  atomic_file.cc
  plot.cc
  yaml_util.cc
  leg_yaml.cc
  scenario_yaml.cc
  timeseries_csv.cc
  simulation_plots.cc
  model_report.cc
  schedule_io.cc
  verify_report.cc
)
target_include_directories(vic_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vic_io
  PUBLIC vic_core vic_sim yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE vic_warnings OpenSSL::Crypto)
