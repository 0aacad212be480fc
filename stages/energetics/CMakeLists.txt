# COM energetics (Eqs 7, 8): pure core, and the stage declaration with its /energetics layout.
quadwalk_library(quadwalk_energetics SOURCES energetics.cpp DEPS quadwalk_common)
quadwalk_library(quadwalk_energetics_stage SOURCES energetics_stage.cpp
  DEPS quadwalk_energetics quadwalk_com quadwalk_h5store)
