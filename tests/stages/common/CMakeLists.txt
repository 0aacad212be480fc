quadwalk_test(test_common SOURCES test_sha256.cpp test_errors.cpp DEPS quadwalk_common)
quadwalk_test(test_h5store SOURCES test_h5store.cpp DEPS quadwalk_h5store)
