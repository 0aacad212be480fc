# Tests of the model stage (docs/stages/model.md).
quadwalk_test(test_model
  SOURCES test_linkage.cpp test_params.cpp test_root_find.cpp test_integrators.cpp
          test_collisions.cpp test_sample.cpp test_compression_ratio.cpp test_paper_checks.cpp
  DEPS quadwalk_model)
