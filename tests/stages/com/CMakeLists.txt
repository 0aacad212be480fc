quadwalk_test(test_com SOURCES test_com_closed_form.cpp test_com_checks.cpp DEPS quadwalk_com)
