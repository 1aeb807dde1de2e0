# The public API that cmake --install puts under include/: the scene, the force laws, the embedding
# API (addToWorld, addWater), a run of the reference and the theory with a controller of one's
# own, reading run records, and the renderer; with every header they include. The rest of
# plugin/include is the project's own and is not installed. tests/cli/install_test.cmake
# compiles one file that includes every installed header against the installed tree, so a
# header missing from this list fails there.
set(CASTOR_PUBLIC_HEADERS
  castor/app/run.hpp
  castor/app/run_session.hpp
  castor/control/control_spec.hpp
  castor/control/controller.hpp
  castor/control/controllers.hpp
  castor/control/gait_modulation.hpp
  castor/core/errors.hpp
  castor/core/euler.hpp
  castor/core/types.hpp
  castor/dynamics/newton_euler.hpp
  castor/gait/gait.hpp
  castor/hydro/added_mass.hpp
  castor/hydro/body_cfd_fit.hpp
  castor/hydro/body_load.hpp
  castor/hydro/buoyancy.hpp
  castor/hydro/current.hpp
  castor/hydro/foot_added_mass.hpp
  castor/hydro/foot_coefficients.hpp
  castor/hydro/foot_force.hpp
  castor/hydro/hull_damping.hpp
  castor/hydro/limb_drag.hpp
  castor/hydro/link_flow.hpp
  castor/hydro/link_loads.hpp
  castor/hydro/munk_moment.hpp
  castor/hydro/web_counter_inertia.hpp
  castor/io/csv_reader.hpp
  castor/io/folder_lock.hpp
  castor/io/posture.hpp
  castor/io/record_columns.hpp
  castor/io/run_folder.hpp
  castor/reference/bullet_robot.hpp
  castor/reference/hydro_plugin.hpp
  castor/reference/joint_drive.hpp
  castor/reference/reference_simulation.hpp
  castor/reference/step_stability.hpp
  castor/reference/swimmer.hpp
  castor/reference/tick_hooks.hpp
  castor/reference/water.hpp
  castor/robot/robot_model.hpp
  castor/robot/urdf_loader.hpp
  castor/scene/scene.hpp
  castor/scene/scene_loader.hpp
  castor/sensors/imu.hpp
  castor/sensors/noise.hpp
  castor/sensors/sensor_set.hpp
  castor/theory/body_frame_dynamics.hpp
  castor/theory/body_state.hpp
  castor/theory/external_loads.hpp
  castor/theory/leg_motion.hpp
  castor/theory/leg_terms_table.hpp
  castor/theory/posture_dynamics.hpp
  castor/theory/theory_simulation.hpp
)
set(CASTOR_PUBLIC_RENDER_HEADERS
  castor/app/render_run.hpp
  castor/render/camera.hpp
  castor/render/frame.hpp
  castor/render/gl_backend.hpp
  castor/render/image.hpp
  castor/render/renderer.hpp
)
