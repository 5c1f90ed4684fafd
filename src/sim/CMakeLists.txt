# sim: the jump as a hybrid system — the phase table, the right-hand side, guards and their
# location, the phase machine and its monitors — and the steppers it integrates with (steppers/).
# odeint's rosenbrock4 (uBLAS) does not compile as C++20 with Boost 1.74: its own C++17 objects.
add_library(jumpsim_rosenbrock4_ublas OBJECT steppers/stepper_rosenbrock.cpp)
set_target_properties(jumpsim_rosenbrock4_ublas PROPERTIES CXX_STANDARD 17
  POSITION_INDEPENDENT_CODE ON)
target_link_libraries(jumpsim_rosenbrock4_ublas PRIVATE Eigen3::Eigen Boost::headers
  jumpsim_warnings jumpsim_lto)

add_library(jumpsim_sim
  param_table.cpp
  number_text.cpp
  params_check.cpp
  result.cpp
  reported_summary.cpp
  phase_table.cpp
  right_hand_side.cpp
  guards.cpp
  event_location.cpp
  drive_work.cpp
  monitors.cpp
  jump_runner.cpp
  jump_events.cpp
  contact_rigid.cpp
  contact_compliant.cpp
  landing_track.cpp
  simulate.cpp
  feet_jump.cpp
  feet_transitions.cpp
  feet_compliant.cpp
  feet_stepper.cpp
  forward_friction.cpp
  forward_law.cpp
  steppers/odeint_steppers.cpp
  steppers/implicit_steppers.cpp
  $<TARGET_OBJECTS:jumpsim_rosenbrock4_ublas>
)
target_include_directories(jumpsim_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/steppers)
target_link_libraries(jumpsim_sim PUBLIC jumpsim_physics PRIVATE Boost::headers fmt::fmt jumpsim_warnings
  jumpsim_lto)
