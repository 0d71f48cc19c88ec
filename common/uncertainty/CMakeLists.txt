srlv_library(srlv_uncertainty SOURCES src/uncertainty.cpp DEPENDS srlv_core)
