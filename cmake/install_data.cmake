# `cmake --install build --prefix P`: mocaman in P/bin and the data it reads (sim/io/paths.h) in
# P/share/mocaman, laid out as in the source tree so that scenarios' relative paths still hold.
include(GNUInstallDirs)
set(MOCAMAN_DATA_DESTINATION ${CMAKE_INSTALL_DATADIR}/mocaman)
install(TARGETS mocaman RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY models scenarios scripts DESTINATION ${MOCAMAN_DATA_DESTINATION} USE_SOURCE_PERMISSIONS)
install(DIRECTORY sim/tasks DESTINATION ${MOCAMAN_DATA_DESTINATION}/sim FILES_MATCHING PATTERN "*.xml")
install(DIRECTORY web/replay DESTINATION ${MOCAMAN_DATA_DESTINATION}/web)
# The browser replay's libraries, from web/node_modules (scripts/setup.sh installs them).
set(_nm web/node_modules)
install(FILES ${_nm}/@mujoco/mujoco/mujoco.js ${_nm}/@mujoco/mujoco/mujoco.wasm
        DESTINATION ${MOCAMAN_DATA_DESTINATION}/${_nm}/@mujoco/mujoco OPTIONAL)
install(FILES ${_nm}/three/build/three.module.js DESTINATION ${MOCAMAN_DATA_DESTINATION}/${_nm}/three/build OPTIONAL)
install(FILES ${_nm}/three/examples/jsm/controls/OrbitControls.js
        DESTINATION ${MOCAMAN_DATA_DESTINATION}/${_nm}/three/examples/jsm/controls OPTIONAL)
install(FILES LICENSE NOTICE CITATION.cff CHANGELOG.md README.md DESTINATION ${MOCAMAN_DATA_DESTINATION})
