quadwalk_library(quadwalk_com SOURCES com.cpp DEPS quadwalk_common Eigen3::Eigen)
