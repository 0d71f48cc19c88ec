# The campaign owner's service pieces: how batches are evaluated (threads, or evaluators over DDS), and
# the results folder's durable files.
add_library(srlv_coordinator STATIC campaign_evaluators.cpp batch_dispatch.cpp evaluator_registry.cpp evaluator_processes.cpp
            durable_file.cpp)
target_include_directories(srlv_coordinator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(spdlog REQUIRED)
target_link_libraries(srlv_coordinator PUBLIC srlv_wire srlv_problem PRIVATE spdlog::spdlog srlv_warnings)

# The campaign as a library (campaign.hpp): both loops, evaluators, checkpoints, progress, results
# folder; run by `srlv optimize`, `srlv study` and srlv-coordinator; and the study runner
# (study_runner.hpp): a study's campaigns over one evaluator pool.
add_library(srlv_campaign STATIC campaign.cpp checkpoint_codec.cpp return_search.cpp results_folder.cpp study_runner.cpp)
target_link_libraries(srlv_campaign PUBLIC srlv_coordinator srlv_report_text srlv_study srlv_problem nlohmann_json::nlohmann_json PRIVATE fmt::fmt srlv_warnings)

add_executable(srlv-coordinator main.cpp)
target_link_libraries(srlv-coordinator PRIVATE srlv_campaign CLI11::CLI11 srlv_warnings)
