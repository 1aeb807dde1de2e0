# castor::core    force laws, gait, robot model, scenes, Newton-Euler, trajectories (no Bullet)
# castor::bullet  the reference simulator: Bullet world, hydrodynamics plugin, joint drive
# castor::app     the run pipeline behind the command line
# castor::render  off-screen renderer (OSMesa), video and stills of runs (CASTOR_BUILD_RENDER)

set(CASTOR_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# The library is built -O3 where the build type would give it CMake's -O2 (RelWithDebInfo, the
# default preset): measured faster for every simulator step (benchmarks/README.md) with
# byte-identical outputs, since without -ffast-math GCC keeps IEEE semantics at -O3 and only
# inlines and vectorises more. Presets that choose their own level (fuzz's -O1, Debug) keep it.
# -fno-math-errno: castor never reads errno after a math function, and with it sqrt is one
# instruction instead of an instruction plus a check and a possible call (the foot force law takes
# several square roots per step); results are unchanged.
# -fno-trapping-math: castor never enables floating-point traps or reads the exception flags, so
# GCC may compute both sides of a selection and pick one, which lets it take loops with a
# selection two values per vector instruction (the theory's limb segments); every operation
# still rounds as IEEE arithmetic does, and results are unchanged.
set(CASTOR_OPTIMIZE -fno-math-errno -fno-trapping-math)
if(CMAKE_CXX_FLAGS_RELWITHDEBINFO MATCHES "-O2")
  list(APPEND CASTOR_OPTIMIZE $<$<CONFIG:RelWithDebInfo>:-O3>)
endif()

# What every castor library has: the castor:: alias, the public headers, the warnings and
# optimisation, and its name in the exported package (castor::<export_name>).
function(castor_library_target target export_name)
  add_library(castor::${export_name} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(${target} PRIVATE ${CASTOR_WARNINGS} ${CASTOR_OPTIMIZE})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name} POSITION_INDEPENDENT_CODE ON)
endfunction()

add_library(castor_core
  src/core/data_paths.cpp
  src/core/euler.cpp
  src/core/file_checks.cpp
  src/core/nearest_name.cpp
  src/core/prefault.cpp
  src/core/number_text.cpp
  src/core/progress.cpp
  src/hydro/foot_coefficients.cpp
  src/hydro/body_cfd_fit.cpp
  src/hydro/body_load.cpp
  src/hydro/link_loads.cpp
  src/hydro/hull_damping.cpp
  src/hydro/current.cpp
  src/hydro/added_mass.cpp
  src/hydro/water_loads.cpp
  src/sensors/noise.cpp
  src/sensors/imu.cpp
  src/sensors/sensor_set.cpp
  src/gait/gait.cpp
  src/control/gait_modulation.cpp
  src/control/controllers.cpp
  src/robot/robot_model.cpp
  src/robot/kinematics.cpp
  src/robot/urdf_loader.cpp
  src/robot/urdf_cache.cpp
  src/robot/package_uri.cpp
  src/mesh/primitives.cpp
  src/mesh/triangle_mesh.cpp
  src/mesh/mesh_cache.cpp
  src/scene/toml_section.cpp
  src/scene/scene_loader.cpp
  src/scene/scene_table_helpers.cpp
  src/scene/scene_tables_run.cpp
  src/scene/scene_tables_robot.cpp
  src/scene/scene_tables_water.cpp
  src/scene/scene_tables_sensing.cpp
  src/scene/ballast.cpp
  src/scene/coefficient_table_file.cpp
  src/scene/water_loads.cpp
  src/scene/hull_coefficients.cpp
  src/dynamics/newton_euler.cpp
  src/io/csv_writer.cpp
  src/io/csv_reader.cpp
  src/io/paper_results.cpp
  src/io/posture.cpp
  src/io/sha256.cpp
  src/io/folder_lock.cpp
  src/io/run_folder.cpp
  src/analysis/posture_stats.cpp
  src/analysis/comparison.cpp
  src/analysis/joint_power.cpp
  src/theory/posture_kinematics.cpp
  src/theory/paper_mass_matrix.cpp
  src/theory/external_loads.cpp
  src/theory/posture_dynamics.cpp
  src/theory/leg_motion.cpp
  src/theory/leg_terms_table.cpp
  src/theory/body_frame_dynamics.cpp
  src/theory/theory_simulation.cpp
)
castor_library_target(castor_core core)
# castor's data (core/data_paths.hpp): a build tree reads the source tree's scenes/, meshes/, data/.
set_source_files_properties(src/core/data_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "CASTOR_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";CASTOR_BUILD_DIR=\"${PROJECT_BINARY_DIR}\"")
target_link_libraries(castor_core PRIVATE ${CMAKE_DL_LIBS})  # dladdr: where the code was loaded from
target_link_libraries(castor_core
  PUBLIC Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model tomlplusplus::tomlplusplus assimp::assimp)
# Run folders: summary.json's record of the files (JSON) and their SHA-256 (OpenSSL's libcrypto).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(castor_core PRIVATE nlohmann_json::nlohmann_json OpenSSL::Crypto)
if(CASTOR_SANITIZE)
  # A program built against an installed sanitize build must be sanitized too: the static
  # libraries need the sanitizer runtimes at link time, and Eigen's allocator differs with
  # __SANITIZE_ADDRESS__ (it stops trusting malloc's alignment), so an Eigen object made in the
  # library and freed in an unsanitized program is a bad free. The exported targets say so.
  target_compile_options(castor_core INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(castor_core INTERFACE -fsanitize=address,undefined)
endif()

add_library(castor_bullet
  src/reference/bullet_robot.cpp
  src/reference/tick_hooks.cpp
  src/reference/multibody_stepper.cpp
  src/reference/lagged_web_added_mass.cpp
  src/reference/joint_drive.cpp
  src/reference/reference_simulation.cpp
  src/reference/swimmer.cpp
  src/reference/water.cpp
  src/reference/step_stability.cpp
  src/reference/web_counter_inertia.cpp
)
castor_library_target(castor_bullet bullet)
# Bullet is public: a user's program includes Bullet to build its own world, and must see the
# same BT_USE_DOUBLE_PRECISION as the library it links.
target_link_libraries(castor_bullet PUBLIC castor_core PkgConfig::BULLET)

add_library(castor_app
  src/app/run.cpp
  src/app/paper_figures.cpp
  src/app/record_table.cpp
  src/app/run_length.cpp
  src/app/trim.cpp
  src/app/modes.cpp
  src/app/ablation.cpp
  src/app/check_run.cpp
  src/app/provenance.cpp
  src/app/sweep_spec.cpp
  src/app/sweep_results.cpp
  src/app/sweep_runner.cpp
  src/app/sweep_slurm.cpp
  src/app/pool_command.cpp
  src/app/sweep_command.cpp
  src/app/figures.cpp
  src/app/shipped_tool.cpp
)
castor_library_target(castor_app app)
target_link_libraries(castor_app PUBLIC castor_bullet PRIVATE nlohmann_json::nlohmann_json)
# Provenance (app/provenance.hpp): the commit is read at every build, the rest at configure time.
add_custom_target(castor_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/castor_git_commit.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/castor_git_commit.hpp
  COMMENT "Reading castor's git commit")
add_dependencies(castor_app castor_git_commit)
target_include_directories(castor_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_source_files_properties(src/app/provenance.cpp PROPERTIES COMPILE_DEFINITIONS
  "CASTOR_VERSION=\"${PROJECT_VERSION}\";CASTOR_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\";CASTOR_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")
target_link_libraries(castor_app PRIVATE tomlplusplus::tomlplusplus)  # sweep files
# castor's helper scripts (app/shipped_tool.hpp), installed beside castor's data: the plotting
# script of castor run --figures and the Dask engine of castor sweep --engine dask.
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/plot_run.py ${PROJECT_SOURCE_DIR}/tools/sweep_dask.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/castor COMPONENT runtime)

set(CASTOR_EXPORTED_TARGETS castor_core castor_bullet castor_app)

# --- castor::validation: `castor validate` (docs/physics.md §8) -------------------------------
# Cases that compare the reference against closed forms, MuJoCo's own fluid model and published
# data. MuJoCo (Debian's libmujoco-dev) is found by header and library, as in benchmarks/.
add_library(castor_validation
  src/validation/suite.cpp
  src/validation/command.cpp
  src/validation/signals.cpp
  src/validation/hull_scene.cpp
  src/validation/closed_form_cases.cpp
  src/validation/web_added_mass_cases.cpp
  src/validation/mujoco_cases.cpp
  src/validation/published_cases.cpp
  src/validation/cfd_data_cases.cpp
  src/validation/sensitivity.cpp
)
castor_library_target(castor_validation validation)
target_link_libraries(castor_validation PUBLIC castor_bullet PRIVATE castor_cfd nlohmann_json::nlohmann_json)  # castor_cfd: the shipped CFD data cases read its study and laws
find_path(CASTOR_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(CASTOR_MUJOCO_LIBRARY mujoco)
if(CASTOR_MUJOCO_INCLUDE_DIR AND CASTOR_MUJOCO_LIBRARY)
  target_include_directories(castor_validation SYSTEM PRIVATE ${CASTOR_MUJOCO_INCLUDE_DIR})
  target_link_libraries(castor_validation PRIVATE ${CASTOR_MUJOCO_LIBRARY})
  target_compile_definitions(castor_validation PRIVATE CASTOR_HAS_MUJOCO=1)
else()
  message(STATUS "castor_validation: MuJoCo not found, its cases report that they cannot run")
endif()

# --- castor::cfd: `castor cfd`, castor's own CFD with OpenFOAM (docs/cfd.md) ----------------
# Writes OpenFOAM cases from castor's inputs, runs them through the sweep engines, reads and fits
# their forces. Neither simulator links or calls it; what it produces is data with provenance.
add_library(castor_cfd
  src/cfd/foam_text.cpp
  src/cfd/stl_text.cpp
  src/cfd/body_geometry.cpp
  src/cfd/rigid_motion.cpp
  src/cfd/web_trajectory.cpp
  src/cfd/web_law.cpp
  src/cfd/history_comparison.cpp
  src/cfd/web_fit.cpp
  src/cfd/web_fit_report.cpp
  src/cfd/case_writer.cpp
  src/cfd/foam_runner.cpp
  src/cfd/force_history.cpp
  src/cfd/convergence.cpp
  src/cfd/harmonic.cpp
  src/cfd/grid_convergence.cpp
  src/cfd/coefficient_fit.cpp
  src/cfd/study.cpp
  src/cfd/case_run.cpp
  src/cfd/study_report.cpp
  src/cfd/cfd_command.cpp
)
castor_library_target(castor_cfd cfd)
target_link_libraries(castor_cfd PUBLIC castor_app PRIVATE nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/plot_cfd.py DESTINATION ${CMAKE_INSTALL_DATADIR}/castor COMPONENT runtime)

# --- castor::render --------------------------------------------------------------------------
# Knows run data, the robot model and meshes; not the simulators, nor castor::app, which it
# neither includes nor links (plugin/layers.cmake). castor::app gains renderRun()
# (app/render_run.hpp) and the definition CASTOR_HAS_RENDER=1 when it is built.
# castor::app does not link the renderer: renderRun() loads it as a module, libcastor_render.so,
# on the first render (docs/architecture.md §3). Linked in, OpenGL, LLVM and
# FFmpeg would be loaded by every castor process, rendering or not, and every forked sweep run
# would bind their symbols again.
if(CASTOR_BUILD_RENDER)
  find_package(Freetype REQUIRED)
  # OpenGL contexts: EGL (Mesa's surfaceless platform) and OSMesa, at least one of the two.
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
  pkg_check_modules(EGL IMPORTED_TARGET egl)
  if(NOT OSMESA_FOUND AND NOT EGL_FOUND)
    message(FATAL_ERROR "the renderer needs EGL (libegl-dev, libegl-mesa0) or OSMesa (libosmesa6-dev)")
  endif()
  pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
  find_package(meshoptimizer REQUIRED)

  # What asking for a render takes (camera modes, OpenGL backends by name), without OpenGL.
  add_library(castor_render_api
    src/render/camera.cpp
    src/render/orbit_camera.cpp
    src/render/gl_backend.cpp
  )
  castor_library_target(castor_render_api render_api)
  target_link_libraries(castor_render_api PUBLIC castor_core)

  add_library(castor_render
    src/render/mesh_geometry.cpp
    src/render/glyph_atlas.cpp
    src/render/renderer.cpp
    src/render/gl_context.cpp
    src/render/thread_cpu.cpp
    src/render/video_writer.cpp
    src/render/png_writer.cpp
    src/render/run_data.cpp
    src/render/render_folder.cpp
  )
  castor_library_target(castor_render render)
  target_link_libraries(castor_render
    PUBLIC castor_render_api castor_core
    PRIVATE Freetype::Freetype PkgConfig::LIBAV meshoptimizer::meshoptimizer nlohmann_json::nlohmann_json)
  if(OSMESA_FOUND)
    target_link_libraries(castor_render PRIVATE PkgConfig::OSMESA)
    target_compile_definitions(castor_render PRIVATE CASTOR_HAVE_OSMESA=1)
  endif()
  if(EGL_FOUND)
    target_link_libraries(castor_render PRIVATE PkgConfig::EGL)
    target_compile_definitions(castor_render PRIVATE CASTOR_HAVE_EGL=1)
  endif()

  # The module: the renderer and its own copy of what it uses of castor, every symbol hidden but
  # the two of render_module_abi.hpp, so that it cannot clash with the castor that loads it.
  add_library(castor_render_module MODULE src/render/render_module.cpp)
  set_target_properties(castor_render_module PROPERTIES
    OUTPUT_NAME castor_render
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/castor
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_compile_options(castor_render_module PRIVATE ${CASTOR_WARNINGS} ${CASTOR_OPTIMIZE})
  target_link_libraries(castor_render_module PRIVATE castor_render)
  target_link_options(castor_render_module PRIVATE -Wl,--exclude-libs,ALL)
  if(NOT CASTOR_SANITIZE)
    target_link_options(castor_render_module PRIVATE -Wl,-z,defs)  # (the sanitizers' runtime is the program's)
  endif()
  install(TARGETS castor_render_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/castor COMPONENT runtime)

  # The loader (src/app/render_run.cpp): where to look, and the build both sides must come from.
  set(castor_render_module_installed ${CMAKE_INSTALL_FULL_LIBDIR}/castor/libcastor_render.so)
  file(RELATIVE_PATH castor_render_module_from_bindir ${CMAKE_INSTALL_FULL_BINDIR} ${castor_render_module_installed})
  target_sources(castor_app PRIVATE src/app/render_run.cpp)
  target_include_directories(castor_app PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/render)
  target_link_libraries(castor_app PUBLIC castor_render_api PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(castor_app PUBLIC CASTOR_HAS_RENDER=1)
  set_source_files_properties(src/app/render_run.cpp PROPERTIES COMPILE_DEFINITIONS
    "CASTOR_RENDER_MODULE_BUILD_PATH=\"$<TARGET_FILE:castor_render_module>\";CASTOR_RENDER_MODULE_INSTALL_PATH=\"${castor_render_module_installed}\";CASTOR_RENDER_MODULE_FROM_BINDIR=\"${castor_render_module_from_bindir}\";CASTOR_RENDER_MODULE_FROM_PREFIX=\"${CMAKE_INSTALL_LIBDIR}/castor/libcastor_render.so\"")

  # The live module: castor.Renderer's off-screen frames of a running simulation and castor view's
  # window (GLFW), on the same renderer, with its own hidden copy of it like the module above;
  # castor::app loads it on first use (src/app/live_view.cpp).
  find_package(glfw3 3.3 REQUIRED)  # Debian: libglfw3-dev
  add_library(castor_live_module MODULE src/render/live_module.cpp src/render/viewer_window.cpp)
  set_target_properties(castor_live_module PROPERTIES
    OUTPUT_NAME castor_live
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/castor
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_compile_options(castor_live_module PRIVATE ${CASTOR_WARNINGS} ${CASTOR_OPTIMIZE})
  target_link_libraries(castor_live_module PRIVATE castor_render glfw)
  if(EGL_FOUND)  # the window lets the renderer's EGL context go before it draws (viewer_window.cpp)
    target_link_libraries(castor_live_module PRIVATE PkgConfig::EGL)
    target_compile_definitions(castor_live_module PRIVATE CASTOR_HAVE_EGL=1)
  endif()
  target_link_options(castor_live_module PRIVATE -Wl,--exclude-libs,ALL)
  if(NOT CASTOR_SANITIZE)
    target_link_options(castor_live_module PRIVATE -Wl,-z,defs)
  endif()
  install(TARGETS castor_live_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/castor COMPONENT runtime)
  set(castor_live_module_installed ${CMAKE_INSTALL_FULL_LIBDIR}/castor/libcastor_live.so)
  file(RELATIVE_PATH castor_live_module_from_bindir ${CMAKE_INSTALL_FULL_BINDIR} ${castor_live_module_installed})
  target_sources(castor_app PRIVATE src/app/live_view.cpp)
  set_source_files_properties(src/app/live_view.cpp PROPERTIES COMPILE_DEFINITIONS
    "CASTOR_LIVE_MODULE_BUILD_PATH=\"$<TARGET_FILE:castor_live_module>\";CASTOR_LIVE_MODULE_INSTALL_PATH=\"${castor_live_module_installed}\";CASTOR_LIVE_MODULE_FROM_BINDIR=\"${castor_live_module_from_bindir}\";CASTOR_LIVE_MODULE_FROM_PREFIX=\"${CMAKE_INSTALL_LIBDIR}/castor/libcastor_live.so\"")
  foreach(side castor_app castor_render_module castor_live_module)
    target_compile_definitions(${side} PRIVATE CASTOR_RENDER_MODULE_BUILD="${PROJECT_BINARY_DIR}")
  endforeach()
  list(APPEND CASTOR_EXPORTED_TARGETS castor_render_api castor_render)
endif()

# --- Install and export: find_package(castor) then target_link_libraries(x castor::bullet) -----
# castor, the Python extension and the renderer's module link castor's libraries statically (a
# castor process relocates less at start-up, and a forked sweep run binds nothing again). A user's program
# gets shared libraries: each castor library has a shared twin built from the same object files
# (compiled once, position-independent), which is what is installed and exported as castor::<name>;
# no static library is installed. Components: runtime (castor, the renderer's module, the data),
# python (the module), development (the shared libraries, the public headers, the CMake package).
set(castor_shared_targets "")
foreach(target ${CASTOR_EXPORTED_TARGETS})
  add_library(${target}_shared SHARED $<TARGET_OBJECTS:${target}>)
  get_target_property(export_name ${target} EXPORT_NAME)
  set_target_properties(${target}_shared PROPERTIES
    OUTPUT_NAME ${target} EXPORT_NAME ${export_name}
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    INSTALL_RPATH "$ORIGIN")  # the libraries find each other in any prefix
  foreach(property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_COMPILE_DEFINITIONS INTERFACE_COMPILE_OPTIONS INTERFACE_LINK_OPTIONS)
    get_target_property(value ${target} ${property})
    if(value)
      set_target_properties(${target}_shared PROPERTIES ${property} "${value}")
    endif()
  endforeach()
  # What the static library links (public and private alike) the twin links privately, castor's own
  # libraries replaced by their twins; what it exports publicly (not $<LINK_ONLY:...>), publicly.
  get_target_property(links ${target} LINK_LIBRARIES)
  get_target_property(interface ${target} INTERFACE_LINK_LIBRARIES)
  set(private_links "")
  set(public_links "")
  foreach(item IN LISTS links)
    if(item MATCHES "^castor_[a-z_]+$" AND item IN_LIST CASTOR_EXPORTED_TARGETS)
      set(item ${item}_shared)
    endif()
    list(APPEND private_links "${item}")
  endforeach()
  foreach(item IN LISTS interface)
    if(item MATCHES "^\\$<LINK_ONLY:")
      continue()
    endif()
    if(item MATCHES "^castor_[a-z_]+$" AND item IN_LIST CASTOR_EXPORTED_TARGETS)
      set(item ${item}_shared)
    endif()
    list(APPEND public_links "${item}")
  endforeach()
  target_link_libraries(${target}_shared PUBLIC ${public_links} PRIVATE ${private_links})
  list(APPEND castor_shared_targets ${target}_shared)
endforeach()

include(CMakePackageConfigHelpers)
install(TARGETS ${castor_shared_targets} EXPORT castorTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
include(public_headers.cmake)
foreach(header ${CASTOR_PUBLIC_HEADERS})
  get_filename_component(header_dir ${header} DIRECTORY)
  install(FILES include/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${header_dir} COMPONENT development)
endforeach()
install(EXPORT castorTargets NAMESPACE castor:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/castor COMPONENT development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/castorConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/castorConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/castor)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/castorConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/castorConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/castorConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/castor COMPONENT development)
