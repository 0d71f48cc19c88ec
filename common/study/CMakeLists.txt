srlv_library(srlv_study SOURCES src/sweep.cpp src/study.cpp DEPENDS srlv_cost srlv_config)
