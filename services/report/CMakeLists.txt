# `srlv report`: one self-contained HTML page per results folder (report.hpp): the HTML and plot
# writers (gnuplot's svg terminal, run as a process) and one page function per kind of folder.
add_library(srlv_report_html STATIC html.cpp plot.cpp report.cpp flight_section.cpp campaign_report.cpp study_report.cpp uncertainty_report.cpp)
target_include_directories(srlv_report_html PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(srlv_report_html PUBLIC srlv_reports nlohmann_json::nlohmann_json PRIVATE fmt::fmt srlv_warnings)
