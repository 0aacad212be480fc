# The uncertainty analysis' pure core: measurement model, random streams, intervals.
quadwalk_test(test_uncertainty SOURCES test_uncertainty.cpp DEPS quadwalk_uncertainty)
