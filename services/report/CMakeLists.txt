# The reports of a design and of a results folder.

# Text and JSON (text/): a fixed design's vehicle, cost and flight reports as the commands print them
# and a campaign writes them into its results folder; the config and version.txt files.
add_library(srlv_report_text STATIC text/load.cpp text/evaluation.cpp text/vehicle_report.cpp text/cost_report.cpp
            text/flight_report.cpp text/text_table.cpp text/version.cpp)
target_include_directories(srlv_report_text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/text)
target_link_libraries(srlv_report_text PUBLIC srlv_problem nlohmann_json::nlohmann_json PRIVATE srlv_warnings)
# `srlv report` (html/): one self-contained HTML page per results folder (report.hpp): the HTML and
# plot writers (gnuplot's svg terminal, run as a process) and one page function per kind of folder.
add_library(srlv_report_html STATIC html/html.cpp html/plot.cpp html/report.cpp html/flight_section.cpp html/campaign_report.cpp
            html/study_report.cpp html/uncertainty_report.cpp)
target_include_directories(srlv_report_html PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/html)
target_link_libraries(srlv_report_html PUBLIC srlv_report_text nlohmann_json::nlohmann_json PRIVATE fmt::fmt srlv_warnings)
