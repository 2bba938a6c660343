# Flight dynamics: Eigen only (plus the header-only error type of formats/result.h). No OSG,
# no GDAL, nothing of the scene; vehicle files are parsed by runtime/fdm_io.
fvss_room(fvss_fdm FOLDER runtime/fdm
  SOURCES
    actuators.cpp aerodynamics.cpp atmosphere.cpp autopilot.cpp earth.cpp flight_model.cpp gear.cpp
    integrator.cpp linear_model.cpp propulsion.cpp rotation.cpp simulation.cpp simulation_outputs.cpp
    simulation_reset.cpp trim.cpp turbulence.cpp vehicle.cpp
    initial_state.cpp trim_control_law.cpp daveml/airframe.cpp daveml/compile.cpp daveml/model.cpp daveml/scattered.cpp daveml/scattered_nd.cpp daveml/spline.cpp daveml/units.cpp
  HEADERS formats/result.h
  PUBLIC_LINKS Eigen3::Eigen)
# The model never reads errno after a math call: without it sqrt is one instruction, which
# matters in a step that must take under a microsecond. Results are unchanged (IEEE as before).
target_compile_options(fvss_fdm PRIVATE -fno-math-errno)
