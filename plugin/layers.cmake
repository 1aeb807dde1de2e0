# The libraries' areas (plugin/src/<area> with plugin/include/castor/<area>) and, for each, the
# areas whose headers it may include. CASTOR_AREAS is in dependency order, lowest first: an area
# may include only areas listed before it, so the layers point one way and form no cycle.
# tests/layers checks every #include "castor/<area>/..." of plugin/ against this table, and that
# every folder of plugin/src and plugin/include/castor is listed here. A new dependency is an
# edit of this file, made on purpose.
set(CASTOR_AREAS
  core gait io mesh sensors hydro control robot analysis dynamics render scene reference theory
  app cfd validation)

set(CASTOR_AREA_USES_core "")
set(CASTOR_AREA_USES_gait core)  # the gait is a pure function of time
set(CASTOR_AREA_USES_io core)
set(CASTOR_AREA_USES_mesh core)
set(CASTOR_AREA_USES_sensors core)
set(CASTOR_AREA_USES_hydro core gait)  # force laws: no Bullet, no files, no simulator
set(CASTOR_AREA_USES_control core gait)
set(CASTOR_AREA_USES_robot core mesh)
set(CASTOR_AREA_USES_analysis core io)
set(CASTOR_AREA_USES_dynamics core robot)
set(CASTOR_AREA_USES_render core io mesh robot)  # run folders, the robot and its meshes; no simulator, no app
set(CASTOR_AREA_USES_scene core gait io mesh sensors hydro control robot)  # io: the hull mesh's SHA-256 a coefficients file names
set(CASTOR_AREA_USES_reference core gait io hydro control robot dynamics scene)
set(CASTOR_AREA_USES_theory core gait io hydro control robot dynamics scene)
set(CASTOR_AREA_USES_app core gait io mesh sensors hydro control robot analysis dynamics render scene reference theory)  # mesh: the file stamps of a sweep run's identity
set(CASTOR_AREA_USES_cfd core io mesh hydro robot dynamics scene app)  # drives OpenFOAM on the sweep engines; no simulator (dynamics: the web's kinematics along the gait)
set(CASTOR_AREA_USES_validation core io analysis scene reference theory cfd)  # cfd, io: the cases that read castor's shipped CFD (its study, web law, histories)
