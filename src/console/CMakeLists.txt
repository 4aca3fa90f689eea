# The operator console (src/console): the web server (Boost.Beast, header-only) and the 1 kHz loop
# that a page drives. The page itself (web/) is bundled by esbuild at build time into
# ${CMAKE_BINARY_DIR}/web.
include(GNUInstallDirs)
find_package(Boost 1.74 REQUIRED)
# libspnav (Debian: libspnav-dev) for the 3Dconnexion space mouse; it ships no CMake or pkg-config
# file.
find_path(SPNAV_INCLUDE_DIR spnav.h REQUIRED)
find_library(SPNAV_LIBRARY spnav REQUIRED)
fictel_add_module(console
  SOURCES console_input.cpp console_operator.cpp scene_json.cpp console_server.cpp rig_view.cpp
          two_arm_rig_view.cpp replica_view.cpp console_run.cpp two_arm_console_run.cpp live_console.cpp
          session_recorder.cpp space_mouse.cpp
  DEPS fictel_scenarios Boost::headers mujoco::mujoco nlohmann_json::nlohmann_json
       Threads::Threads ${SPNAV_LIBRARY})
target_include_directories(fictel_console SYSTEM PRIVATE ${SPNAV_INCLUDE_DIR})
# GCC 12's -Wnull-dereference is a middle-end warning: it fires inside Asio's inlined scheduler
# (boost/asio/detail/impl/scheduler.ipp), which the system-header exemption does not cover.
set_source_files_properties(console_server.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_compile_definitions(fictel_console PRIVATE "FICTEL_BUILD_DIR=\"${CMAKE_BINARY_DIR}\"")

# The page: web/src → web/console.js (three.js from web/node_modules, installed by `npm ci`).
set(_web_src ${CMAKE_SOURCE_DIR}/web)
set(_web_out ${CMAKE_BINARY_DIR}/web)
set(_esbuild ${_web_src}/node_modules/.bin/esbuild)
file(GLOB _web_sources CONFIGURE_DEPENDS ${_web_src}/src/*.js)
if(EXISTS ${_esbuild})
  add_custom_command(
    OUTPUT ${_web_out}/console.js ${_web_out}/index.html ${_web_out}/console.css
    COMMAND ${_esbuild} ${_web_src}/src/main.js --bundle --minify --format=esm --log-level=warning
            --outfile=${_web_out}/console.js
    COMMAND ${CMAKE_COMMAND} -E copy ${_web_src}/index.html ${_web_src}/console.css ${_web_out}/
    DEPENDS ${_web_sources} ${_web_src}/index.html ${_web_src}/console.css ${_web_src}/package-lock.json
    COMMENT "Bundling the console page (esbuild)")
  add_custom_target(fictel_console_web ALL DEPENDS ${_web_out}/console.js)
  install(DIRECTORY ${_web_out}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fictel/web)
else()
  message(WARNING "web/node_modules is missing (run `npm ci` in web/, as scripts/setup.sh does): "
                  "`fictel console` will have no page")
endif()
