# The installed tool (CTest label `install`): tests/install/install_test.sh <build dir> <check>.
foreach(check prefix data-dir deb)
  add_test(NAME install_${check}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${check})
  set_tests_properties(install_${check} PROPERTIES LABELS install TIMEOUT 600 SKIP_RETURN_CODE 77)
endforeach()
# cpack and two installs write the same staging directories under the build tree.
set_tests_properties(install_prefix install_data-dir install_deb PROPERTIES RESOURCE_LOCK
                     fictel_install)
