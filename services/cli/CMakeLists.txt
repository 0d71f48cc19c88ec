# The command-line front end: argument parsing and printing of the subcommands; the work is done by
# the libraries below it (services/coordinator, services/report, common/).
add_library(srlv_cli STATIC commands.cpp cost_command.cpp simulate_command.cpp optimize_command.cpp vehicle_command.cpp validate_command.cpp
            sweep_command.cpp study_command.cpp report_command.cpp sensitivity_command.cpp montecarlo_command.cpp)
target_include_directories(srlv_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(srlv_cli PUBLIC srlv_report_text srlv_report_html srlv_problem srlv_campaign srlv_study srlv_uncertainty srlv_validation
                      CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE srlv_warnings)

add_executable(srlv main.cpp)
target_link_libraries(srlv PRIVATE srlv_cli srlv_warnings)
