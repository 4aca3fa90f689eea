# `cmake --install build --prefix P`: P/bin/fictel and its data in P/share/fictel/{configs,models},
# which the binary finds from its own location (src/config/data_dir.cpp). `cpack -G DEB` in the
# build directory packs the same tree as fictel_<version>_<arch>.deb.
include(GNUInstallDirs)
install(TARGETS fictel_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/configs ${CMAKE_SOURCE_DIR}/models
        DESTINATION ${CMAKE_INSTALL_DATADIR}/fictel)
install(FILES ${CMAKE_SOURCE_DIR}/LICENSE ${CMAKE_SOURCE_DIR}/README.md
        ${CMAKE_SOURCE_DIR}/docs/network.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
# The test PKI for `fictel master|replica --secure` (docs/network.md).
install(PROGRAMS ${CMAKE_SOURCE_DIR}/scripts/make_test_security.sh
        DESTINATION ${CMAKE_INSTALL_DATADIR}/fictel/scripts)

set(CPACK_PACKAGE_NAME fictel)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "fictel maintainers")
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Apache-2.0: the text is installed as share/doc/fictel/LICENSE (DEB has no license field).
set(CPACK_PACKAGE_DESCRIPTION
    "Bilateral teleoperation of torque-controlled Franka Panda arms with Fractal Impedance Control, on a simulated (MuJoCo) setup. License: Apache-2.0.")
# The shared libraries (libmujoco2.2.2, libyaml-cpp0.7, libstdc++6...) come from dpkg-shlibdeps
# (package dpkg-dev); gnuplot draws every run's figure and is not linked.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "gnuplot-nox | gnuplot")
include(CPack)
