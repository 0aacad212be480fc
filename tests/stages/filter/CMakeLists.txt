# Tests of the filter stage; the scipy fixtures come from scripts/make_filter_fixtures.py.
quadwalk_test(test_filter
  SOURCES test_butterworth.cpp test_zero_lag.cpp test_params.cpp test_filter.cpp
  DEPS quadwalk_filter)
