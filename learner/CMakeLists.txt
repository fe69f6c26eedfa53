# learner/: the Q-network and the learning math on LibTorch, usable without
# DDS or the simulator. Few translation units include <torch/torch.h>
# (~20 s and ~1.2 GB each to compile).

add_library(trackgym_learning STATIC
  src/acting_policy.cc
  src/learner_checkpoint.cc
  src/learner_config.cc
  src/q_network.cc
  src/r2d2_learner.cc
  src/sequence_targets.cc
  src/weights_blob.cc)
target_include_directories(trackgym_learning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(trackgym_learning PUBLIC trackgym_common ${TORCH_LIBRARIES})
trackgym_strict_warnings(trackgym_learning)
