quadwalk_test(test_common SOURCES test_sha256.cpp test_errors.cpp DEPS quadwalk_common)
