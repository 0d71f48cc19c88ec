# A fixed design's reports (vehicle, cost, flight) from its config: the commands print them, the
# campaign library (services/coordinator) writes them into a results folder.
add_library(srlv_reports STATIC load.cpp evaluation.cpp vehicle_report.cpp cost_report.cpp flight_report.cpp text_table.cpp version.cpp)
target_include_directories(srlv_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(srlv_reports PUBLIC srlv_problem srlv_validation nlohmann_json::nlohmann_json PRIVATE srlv_warnings)
# `srlv --version` and every results folder's version.txt: the project version and the git commit of the configured tree.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE SRLV_GIT_COMMIT
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SRLV_GIT_COMMIT)
  set(SRLV_GIT_COMMIT unknown)
endif()
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS "SRLV_VERSION=\"${PROJECT_VERSION}\";SRLV_GIT_COMMIT=\"${SRLV_GIT_COMMIT}\"")

# The command-line front end: argument parsing and printing of the subcommands.
add_library(srlv_cli STATIC commands.cpp cost_command.cpp simulate_command.cpp optimize_command.cpp vehicle_command.cpp validate_command.cpp
            sweep_command.cpp study_command.cpp report_command.cpp)
target_include_directories(srlv_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(srlv_cli PUBLIC srlv_reports srlv_report_html srlv_problem srlv_campaign srlv_study CLI11::CLI11 nlohmann_json::nlohmann_json
                      PRIVATE srlv_warnings)

# srlv sensitivity and srlv montecarlo (issue 12): the uncertainty of a fixed design; the plan of a
# Monte Carlo (its samples and their evaluation) is shared with srlv-evaluator, which serves its samples.
add_library(srlv_uncertainty_plan STATIC uncertainty.cpp montecarlo.cpp)
target_include_directories(srlv_uncertainty_plan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(srlv_uncertainty_plan PUBLIC srlv_reports srlv_study srlv_uncertainty srlv_problem nlohmann_json::nlohmann_json
                      PRIVATE srlv_warnings)
add_library(srlv_uncertainty_commands STATIC sensitivity_command.cpp montecarlo_command.cpp)
target_link_libraries(srlv_uncertainty_commands PUBLIC srlv_uncertainty_plan srlv_campaign CLI11::CLI11 PRIVATE srlv_warnings)
target_link_libraries(srlv_cli PUBLIC srlv_uncertainty_commands)

add_executable(srlv main.cpp)
target_link_libraries(srlv PRIVATE srlv_cli srlv_warnings)
