find_package(GTest REQUIRED)
include(GoogleTest)
add_library(srlv_test_support INTERFACE)
target_include_directories(srlv_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# Unit tests: each relation against a hand calculation or an analytic result; unit/<library>/ holds
# the tests of common/<library> or services/<library>.
srlv_add_test(unit_core SOURCES unit/core/core_test.cpp DEPENDS srlv_core LABELS unit)
srlv_add_test(unit_propellants SOURCES unit/propellants/propellants_test.cpp DEPENDS srlv_propellants LABELS unit)
srlv_add_test(unit_propulsion SOURCES unit/propulsion/propulsion_test.cpp DEPENDS srlv_propulsion LABELS unit)
srlv_add_test(unit_nozzle_flow SOURCES unit/propulsion/nozzle_flow_test.cpp DEPENDS srlv_config LABELS unit EXAMPLES)
srlv_add_test(unit_structures SOURCES unit/structures/structures_test.cpp DEPENDS srlv_structures LABELS unit)
srlv_add_test(unit_vehicle SOURCES unit/vehicle/vehicle_test.cpp DEPENDS srlv_vehicle LABELS unit)
srlv_add_test(unit_model_factors SOURCES unit/vehicle/model_factors_test.cpp DEPENDS srlv_config srlv_validation LABELS unit)
srlv_add_test(unit_config SOURCES unit/config/config_test.cpp unit/config/config_ranges_test.cpp DEPENDS srlv_config LABELS unit)
srlv_add_test(unit_uncertainty SOURCES unit/uncertainty/uncertainty_test.cpp DEPENDS srlv_uncertainty LABELS unit)
srlv_add_test(unit_cost SOURCES unit/cost/cost_test.cpp unit/cost/cost_model_test.cpp unit/cost/cost_calibration_test.cpp
              DEPENDS srlv_cost LABELS unit)
srlv_add_test(unit_environment SOURCES unit/environment/environment_test.cpp DEPENDS srlv_environment LABELS unit)
srlv_add_test(unit_aerodynamics SOURCES unit/aerodynamics/aerodynamics_test.cpp DEPENDS srlv_aerodynamics LABELS unit)
# The flight tests fly common/validation's Falcon 9 and SES-10 cases.
srlv_add_test(unit_trajectory SOURCES unit/trajectory/trajectory_test.cpp DEPENDS srlv_validation LABELS unit)
srlv_add_test(unit_ascent SOURCES unit/trajectory/ascent_test.cpp DEPENDS srlv_validation srlv_problem LABELS unit)
srlv_add_test(unit_descent SOURCES unit/trajectory/descent_test.cpp DEPENDS srlv_validation LABELS unit)
srlv_add_test(unit_optimization SOURCES unit/optimization/optimization_test.cpp DEPENDS srlv_optimization LABELS unit)
srlv_add_test(unit_problem SOURCES unit/problem/problem_test.cpp unit/problem/evaluate_test.cpp DEPENDS srlv_problem LABELS unit EXAMPLES)
srlv_add_test(unit_reuse_problem SOURCES unit/problem/reuse_problem_test.cpp DEPENDS srlv_problem LABELS unit)
srlv_add_test(unit_config_number SOURCES unit/study/config_number_test.cpp DEPENDS srlv_study LABELS unit)
srlv_add_test(unit_study_plan SOURCES unit/study/study_plan_test.cpp DEPENDS srlv_study LABELS unit)
srlv_add_test(unit_study_sweep SOURCES unit/study/study_sweep_test.cpp DEPENDS srlv_study srlv_config LABELS unit EXAMPLES)

# Validation tests: the thesis's validation tables (section 3.5).
srlv_add_test(validation_vehicle SOURCES validation/vehicle_validation_test.cpp DEPENDS srlv_validation LABELS validation)
srlv_add_test(validation_cost SOURCES validation/cost_validation_test.cpp DEPENDS srlv_validation LABELS validation)
srlv_add_test(validation_flight SOURCES validation/flight_validation_test.cpp DEPENDS srlv_validation LABELS validation)

# Command-line contracts on the real executable.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli_contract
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_contract_test.py $<TARGET_FILE:srlv>
                 ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(cli_contract PROPERTIES LABELS cli)
srlv_test_domains(cli_contract 1)  # srlv optimize --evaluators 2
add_test(NAME cli_examples
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli/examples_test.py $<TARGET_FILE:srlv> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(cli_examples PROPERTIES LABELS cli TIMEOUT 600)
# srlv report in headless Chromium (issue 13): each kind of report renders with no console error, its
# images decode, its tables hold the figures of the JSON beside them; screenshots in report_browser/.
add_test(NAME cli_report_browser
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_browser_test.py $<TARGET_FILE:srlv> ${PROJECT_SOURCE_DIR}/examples
                 ${CMAKE_CURRENT_BINARY_DIR}/report_browser)
set_tests_properties(cli_report_browser PROPERTIES LABELS cli TIMEOUT 240)

# Benchmarks (run by hand; figures go into the closing notes, never into assertions).
if(SRLV_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  srlv_add_benchmark(bench_vehicle SOURCES benchmarks/bench_vehicle.cpp DEPENDS srlv_cost)
  find_package(Pagmo QUIET)
  if(Pagmo_FOUND)
    add_executable(bench_optimizers benchmarks/bench_optimizers.cpp)
    target_link_libraries(bench_optimizers PRIVATE srlv_problem Pagmo::pagmo benchmark::benchmark)
    srlv_use_examples(bench_optimizers)
  endif()
  srlv_add_benchmark(bench_problem SOURCES benchmarks/bench_problem.cpp DEPENDS srlv_problem EXAMPLES)
  srlv_add_benchmark(bench_flight SOURCES benchmarks/bench_flight.cpp DEPENDS srlv_validation)
  srlv_add_benchmark(bench_sweep SOURCES benchmarks/bench_sweep.cpp DEPENDS srlv_study srlv_config EXAMPLES)
  srlv_add_benchmark(bench_dds_throughput SOURCES benchmarks/bench_dds_throughput.cpp DEPENDS srlv_coordinator)
  target_compile_definitions(bench_dds_throughput PRIVATE SRLV_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy" SRLV_EVALUATOR="$<TARGET_FILE:srlv-evaluator>")
  add_dependencies(bench_dds_throughput srlv-evaluator)
  srlv_add_benchmark(bench_uncertainty SOURCES benchmarks/bench_uncertainty.cpp DEPENDS srlv_uncertainty EXAMPLES)
endif()

# Integration: real coordinator and evaluator processes over Cyclone DDS on loopback.
# srlv_test_domains gives each test on DDS as many domains of its own as it has runs that need one apart.
add_test(NAME integration_dds_campaign
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/dds_campaign_test.py $<TARGET_FILE:srlv>
                 ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/deploy)
set_tests_properties(integration_dds_campaign PROPERTIES LABELS "integration;fault" TIMEOUT 600)
srlv_test_domains(integration_dds_campaign 7)
add_test(NAME integration_sweep
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/sweep_test.py $<TARGET_FILE:srlv> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(integration_sweep PROPERTIES LABELS "integration;cli" TIMEOUT 120)
srlv_test_domains(integration_sweep 2)
add_test(NAME integration_uncertainty
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/uncertainty_test.py $<TARGET_FILE:srlv> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(integration_uncertainty PROPERTIES LABELS "integration;cli" TIMEOUT 300)
add_test(NAME integration_dds_montecarlo
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/dds_montecarlo_test.py $<TARGET_FILE:srlv>
                 ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/deploy)
set_tests_properties(integration_dds_montecarlo PROPERTIES LABELS "integration;fault" TIMEOUT 300)
srlv_test_domains(integration_dds_montecarlo 2)
add_test(NAME integration_dds_study
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/dds_study_test.py $<TARGET_FILE:srlv>
                 ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/deploy)
set_tests_properties(integration_dds_study PROPERTIES LABELS "integration;fault" TIMEOUT 600)
srlv_test_domains(integration_dds_study 4)
srlv_add_test(integration_dds_faults SOURCES integration/dds_faults_test.cpp DEPENDS srlv_coordinator
              LABELS "integration;fault" DOMAINS 1)
target_compile_definitions(integration_dds_faults PRIVATE SRLV_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy")

# The service under attack (issue 14): a hostile participant (forged results, a fake problem, a
# ghost evaluator) and a second coordinator of the same campaign id, on real processes.
add_executable(hostile_peer integration/hostile_peer.cpp)
target_link_libraries(hostile_peer PRIVATE srlv_wire srlv_warnings)
add_test(NAME integration_dds_hostile
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/dds_hostile_test.py $<TARGET_FILE:srlv-coordinator>
                 $<TARGET_FILE:srlv-evaluator> $<TARGET_FILE:hostile_peer> ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/deploy)
set_tests_properties(integration_dds_hostile PROPERTIES LABELS "integration;fault" TIMEOUT 300)
srlv_test_domains(integration_dds_hostile 6)
# DDS Security (issue 14): a secured campaign completes, an unauthenticated participant's forged
# Results and fake Problem reach no one (the same attack without security does); srlv study, sweep
# --reoptimize and montecarlo --evaluators secure their evaluator processes; bad folders and domains
# above 230 with --security exit 2.
add_test(NAME integration_dds_security
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/dds_security_test.py $<TARGET_FILE:srlv-coordinator>
                 $<TARGET_FILE:srlv-evaluator> $<TARGET_FILE:hostile_peer> ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/deploy $<TARGET_FILE:srlv>)
set_tests_properties(integration_dds_security PROPERTIES LABELS "integration;fault" TIMEOUT 300)
srlv_test_domains(integration_dds_security 8)
# Process lifecycle and data safety (issue 14): idle evaluator CPU, early errors, a stopped evaluator,
# a full disk and --resume, a folder that disagrees with its checkpoint, configs that are not files.
add_test(NAME integration_lifecycle
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/lifecycle_test.py $<TARGET_FILE:srlv> ${PROJECT_SOURCE_DIR}/examples
                 ${PROJECT_SOURCE_DIR}/deploy ${PROJECT_SOURCE_DIR}/idl)
set_tests_properties(integration_lifecycle PROPERTIES LABELS "integration;fault" TIMEOUT 300)
srlv_test_domains(integration_lifecycle 12)  # the idle evaluator, 10 early errors, the stopped evaluator
# Bounded memory (issue 14): 20 000 generations against a null evaluator, RSS within 4 MB after warm-up.
add_test(NAME integration_memory
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/memory_test.py $<TARGET_FILE:srlv-coordinator>
                 $<TARGET_FILE:srlv-evaluator> ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/deploy)
set_tests_properties(integration_memory PROPERTIES LABELS "integration;fault" TIMEOUT 450)
srlv_test_domains(integration_memory 1)
# A deterministic fuzz sample of the config reader (issue 14): exit 0 or 2, never a crash or a hang.
add_test(NAME cli_config_fuzz
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli/config_fuzz_test.py $<TARGET_FILE:srlv> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(cli_config_fuzz PROPERTIES LABELS cli TIMEOUT 300)
add_subdirectory(fuzz)  # the libFuzzer target, with clang only (scripts/fuzz-config.sh)

# Golden regression results (tests/regression/README.md): fixed-seed answers of the reference
# campaign, the SES-10 example and a study variant, compared with the committed goldens.
add_test(NAME regression_goldens
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/regression/regression_test.py $<TARGET_FILE:srlv>
                 ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_SOURCE_DIR}/regression/golden ${CMAKE_CURRENT_BINARY_DIR}/regression)
set_tests_properties(regression_goldens PROPERTIES LABELS regression TIMEOUT 300)

# The wire's conversions between the C++ messages and the idlc C structs, through their CDR encoding,
# without a DDS participant.
srlv_add_test(unit_wire SOURCES unit/wire/convert_test.cpp DEPENDS srlv_wire LABELS unit)
# The exit status of an exception escaping a main, the same for every executable (services/wire/exit_status.hpp).
srlv_add_test(unit_exit_status SOURCES unit/wire/exit_status_test.cpp DEPENDS srlv_wire srlv_config LABELS unit)
# The campaign identity: SHA-256 of the config text (services/wire/config_identity.hpp).
srlv_add_test(unit_config_identity SOURCES unit/wire/config_identity_test.cpp DEPENDS srlv_wire LABELS unit)
# The coordinator's dispatch rules without DDS: chunk sizes, a batch's chunks, the evaluators' registry
# and circuit breaker.
srlv_add_test(unit_coordinator
              SOURCES unit/coordinator/chunk_size_test.cpp unit/coordinator/evaluator_registry_test.cpp unit/coordinator/batch_dispatch_test.cpp
              DEPENDS srlv_coordinator LABELS unit)
# No function over 120 lines in common/ or services/ (scripts/check-function-length.py), and the
# script itself on a file whose functions' extents are counted by hand.
add_test(NAME style_function_length COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-function-length.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME style_function_length_script
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/style/check_function_length_test.py
                 ${PROJECT_SOURCE_DIR}/scripts/check-function-length.py)
set_tests_properties(style_function_length style_function_length_script PROPERTIES LABELS style)
# The code's format (.clang-format: Google's style, 120 columns) and no line of C++ over 120 columns.
find_program(CLANG_FORMAT clang-format REQUIRED)
add_test(NAME style_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(style_format PROPERTIES LABELS style)
