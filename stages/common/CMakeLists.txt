quadwalk_library(quadwalk_common SOURCES errors.cpp sha256.cpp)
