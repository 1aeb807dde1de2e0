# castor's data in the installed layout, and the Debian package (CPack).
#
#   <prefix>/bin/castor                          the command line (component runtime)
#   <prefix>/lib/castor/libcastor_render.so      the renderer's module, loaded on the first render
#   <prefix>/share/castor/                       scenes/, meshes/, data/, sweeps/, docs/, README.md,
#                                                plot_run.py: what core/data_paths.hpp finds
#   <prefix>/lib/python3*/dist-packages/castor   the Python module (component python)
#   <prefix>/lib/libcastor_*.so, include/castor, lib/cmake/castor   (component development)
#
# `cpack --config build/default/CPackConfig.cmake` packs the build tree as it is (no rebuild):
# castor_<version>_<arch>.deb, installed under /usr, stripped, with the Python module in Debian's
# /usr/lib/python3/dist-packages.

# The CFD studies' per-case run folders (data/cfd/results/<study>/runs: force histories, residuals
# and logs, the provenance behind each report, 10 MB) stay in the source tree; the package carries
# the reports, their figures and the hull's coefficients file a scene names.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/meshes ${PROJECT_SOURCE_DIR}/data
                  ${PROJECT_SOURCE_DIR}/sweeps ${PROJECT_SOURCE_DIR}/docs
        DESTINATION ${CMAKE_INSTALL_DATADIR}/castor COMPONENT runtime
        REGEX "/data/cfd/results/[^/]+/runs$" EXCLUDE)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/castor COMPONENT runtime)

set(CPACK_PACKAGE_NAME castor)
set(CPACK_PACKAGE_VENDOR "castor")
set(CPACK_PACKAGE_CONTACT "castor maintainers <castor@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)  # the build's debug info stays in the build tree
set(CPACK_PACKAGE_FILE_NAME "castor_${PROJECT_VERSION}_amd64")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
  "Swimming posture dynamics of a beaver-like paddling robot\n"
  "A reference simulator in Bullet with a hydrodynamics plugin, the paper's analytic posture model\n"
  "beside it, validation cases, sweeps and off-screen rendering: the castor command, its Python\n"
  "module, the shared libraries with their headers and CMake package, and the shipped scenes,\n"
  "meshes and data in /usr/share/castor.")
# The libraries' own dependencies from dpkg-shlibdeps; the Python module's and the figure
# script's by hand; what a program built against castor's CMake package needs as Recommends.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${CMAKE_INSTALL_LIBDIR}")
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3 (>= 3.11), python3 (<< 3.12), python3-numpy")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-matplotlib, libbullet-dev, libeigen3-dev")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "ffmpeg, libglfw3")
# Debian's python3 reads packages from /usr/lib/python3/dist-packages; `cmake --install` puts the
# module where a /usr/local install is read from (lib/python3.X/dist-packages).
set(CASTOR_CPACK_PYTHON_FROM "${CASTOR_PYTHON_INSTALL_DIR}")
set(CASTOR_CPACK_PYTHON_TO "lib/python3/dist-packages")
configure_file(${PROJECT_SOURCE_DIR}/cmake/cpack_python_dir.cmake.in ${PROJECT_BINARY_DIR}/cpack_python_dir.cmake @ONLY)
set(CPACK_PRE_BUILD_SCRIPTS ${PROJECT_BINARY_DIR}/cpack_python_dir.cmake)
set(CPACK_OUTPUT_FILE_PREFIX ${PROJECT_BINARY_DIR}/package)
include(CPack)
