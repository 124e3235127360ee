# The generic batched multibody engine: knows nothing about UBot.
set(UBOT_BLOCK_SOURCES block_dynamics.cpp block_contacts.cpp block_step.cpp)
add_library(ubot_engine
  model_builder.cpp
  batch_state.cpp
  block_plan.cpp
  algebra.cpp
  kinematics.cpp
  articulated_body.cpp
  reference_dynamics.cpp
  robot_kinematics.cpp
  box_box.cpp
  block_workspace.cpp
  self_contacts.cpp
  step.cpp
  ${UBOT_BLOCK_SOURCES}
)
target_include_directories(ubot_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ubot_engine PUBLIC Eigen3::Eigen PRIVATE TBB::tbb)
# The block code once more for each other lane type (lanes.hpp, BlockKind):
# double at half and a quarter of the register, float whole, half and a
# quarter. The same sources, their names in inline namespaces of their own.
foreach(kind 1 2 3 4 5)
  add_library(ubot_engine_blocks_${kind} OBJECT ${UBOT_BLOCK_SOURCES})
  target_compile_definitions(ubot_engine_blocks_${kind} PRIVATE UBOT_BLOCK_KIND=${kind})
  target_include_directories(ubot_engine_blocks_${kind} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(ubot_engine_blocks_${kind} PRIVATE Eigen3::Eigen)
  target_compile_options(ubot_engine_blocks_${kind} PRIVATE -ffp-contract=off)
  target_sources(ubot_engine PRIVATE $<TARGET_OBJECTS:ubot_engine_blocks_${kind}>)
endforeach()
# No fused multiply-add contraction, so the bits of a step do not depend on
# where the compiler chooses to fuse (which follows -march and its inlining).
# PUBLIC: the engine's headers define inline functions (the algebra) that
# every file including them compiles, ubot/'s controllers among them; one
# flag everywhere, so whichever copy the linker keeps computes the same.
target_compile_options(ubot_engine PUBLIC -ffp-contract=off)
