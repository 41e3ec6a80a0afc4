# Unit tests of framework/src/learn (orfield::learn, LibTorch).
orfield_add_test(learn_test SOURCES
  network_spec_test.cpp
  loss_test.cpp
  field_model_test.cpp
  overfit_test.cpp
  train_config_test.cpp
  shipped_model_test.cpp
  trajectory_test.cpp
  LINK orfield::learn)
