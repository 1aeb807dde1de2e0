# The public API, what cmake --install puts under include/: the scene and its loader, the
# embedding API (addToWorld's Swimmer, addWater's Water and their step limits), a run of the
# reference and the theory with a controller of one's own, the theory simulator, and reading run
# records; with the headers of the types they hold (the scene's parameters of the force laws, the
# sensors, the gait and the controllers' specs). The rest of plugin/include is castor's own: the
# force laws, the simulators' parts, the run pipeline's, the renderer's; castor's targets, tests
# and Python module include it from the source tree. At most 25 (README.md lists them);
# tests/cli/install_headers_test.cmake holds the count and compiles each installed header on its
# own against the installed tree alone.
set(CASTOR_PUBLIC_HEADERS
  castor/app/run.hpp
  castor/control/control_spec.hpp
  castor/control/controller.hpp
  castor/control/controllers.hpp
  castor/control/gait_modulation.hpp
  castor/core/errors.hpp
  castor/core/euler.hpp
  castor/core/types.hpp
  castor/gait/gait.hpp
  castor/hydro/body_cfd_fit.hpp
  castor/hydro/current.hpp
  castor/hydro/foot_coefficients.hpp
  castor/hydro/hull_damping.hpp
  castor/hydro/link_geometry.hpp
  castor/io/csv_reader.hpp
  castor/io/posture.hpp
  castor/reference/step_stability.hpp
  castor/reference/swimmer.hpp
  castor/reference/water.hpp
  castor/robot/robot_model.hpp
  castor/scene/scene.hpp
  castor/scene/scene_loader.hpp
  castor/sensors/sensor_specs.hpp
  castor/theory/body_state.hpp
  castor/theory/theory_simulation.hpp
)
