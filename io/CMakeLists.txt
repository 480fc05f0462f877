# The file formats of the model's own types: legs, scenarios, schedules,
# design problems, gain tables, robot parameters, certificates and the
# JSON and YAML they are written in. The views of results are in report/.
add_library(vic_io
  yaml_util.cc
  input_file.cc
  leg_yaml.cc
  mjcf.cc
  urdf_leg.cc
  scenario_yaml.cc
  timeseries_csv.cc
  schedule_io.cc
  gain_table_csv.cc
  design_problem_yaml.cc
  design_problem_writer.cc
  leg_design_problem.cc
  leg_provenance.cc
  sha256.cc
  robot_gain_table.cc
  ros2_params_yaml.cc
  gain_table_header.cc
  json_input.cc
  verify_json.cc
  certificate_json.cc
  certificate_check.cc
  certificate_trajectory.cc
  design_export.cc
  ${CMAKE_CURRENT_BINARY_DIR}/default_design_problem.cc
)
# The default design problem, built in so that `vic design` runs anywhere.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/default_design.yaml)
file(READ ${PROJECT_SOURCE_DIR}/data/default_design.yaml VIC_DEFAULT_DESIGN_YAML)
configure_file(default_design_problem.cc.in ${CMAKE_CURRENT_BINARY_DIR}/default_design_problem.cc @ONLY)
target_include_directories(vic_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vic_io
  PUBLIC vic_output vic_designer vic_core vic_sim yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE vic_warnings OpenSSL::Crypto urdfdom::urdfdom_model)
