quadwalk_library(
    quadwalk_com SOURCES com.cpp com_h5.cpp DEPS quadwalk_common quadwalk_h5store Eigen3::Eigen)
