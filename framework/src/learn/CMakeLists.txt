# orfield::learn (liborfield_learn.so): the DeepOrField network and the end-to-end baseline's on
# LibTorch, their training (`orfield train`) and inference (the `deep` field source, the
# `end_to_end` planner). A library of its own so that only
# what learns or infers loads LibTorch; its public headers (include/orfield/learn/) are
# LibTorch-free, salsanext.hpp is the one private header that includes it.
find_package(Torch REQUIRED)
add_library(orfield_learn SHARED
  network_spec.cpp
  model_card.cpp
  salsanext.cpp
  trajectory_net.cpp
  networks.cpp
  model_input.cpp
  training_batch.cpp
  field_recipe.cpp
  trajectory_recipe.cpp
  field_model.cpp
  trajectory_model.cpp
  sample_stream.cpp
  train_config.cpp
  trainer.cpp
  loss_curve.cpp
  shipped_model.cpp)
add_library(orfield::learn ALIAS orfield_learn)
set_target_properties(orfield_learn PROPERTIES
  OUTPUT_NAME orfield_learn
  EXPORT_NAME learn
  VERSION ${PROJECT_VERSION}
  SOVERSION ${ORFIELD_ABI_MAJOR})
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_link_libraries(orfield_learn
  PUBLIC orfield::framework
  PRIVATE ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS} nlohmann_json::nlohmann_json opencv_core opencv_imgproc
          opencv_imgcodecs Threads::Threads)
target_include_directories(orfield_learn SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
orfield_set_warnings(orfield_learn)

# The shipped model beside the build tree's lib/ as in an install (shipped_model.hpp).
file(GLOB _orfield_models CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/models/*.pt"
     "${PROJECT_SOURCE_DIR}/models/*.json")
foreach(_model IN LISTS _orfield_models)
  get_filename_component(_name "${_model}" NAME)
  configure_file("${_model}" "${PROJECT_BINARY_DIR}/share/orfield/models/${_name}" COPYONLY)
endforeach()
