srlv_library(srlv_study SOURCES src/sweep.cpp DEPENDS srlv_cost)
