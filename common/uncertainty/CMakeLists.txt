# The distributions and statistics (uncertainty.hpp), and the uncertainty of a design: its uncertain
# parameters and their evaluation through the problem's pipeline (design_uncertainty.hpp), and the
# Monte Carlo plan (montecarlo.hpp) that srlv montecarlo and srlv-evaluator share.
srlv_library(srlv_uncertainty SOURCES src/uncertainty.cpp src/design_uncertainty.cpp src/montecarlo.cpp
             DEPENDS srlv_core srlv_problem srlv_study srlv_validation)
