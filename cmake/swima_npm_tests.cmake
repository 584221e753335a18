# swima_npm_test_packages(TARGET COMMENT): the npm packages of the calling test folder
# (package.json there) installed into its node_modules/ at build time, when missing or when
# package.json changed. Sets SWIMA_NODE, SWIMA_NPM and, in the caller, SWIMA_NODE_MODULES;
# SWIMA_NODE is false when node or npm is missing (the caller then registers no Node test).
function(swima_npm_test_packages target comment)
  find_program(SWIMA_NODE node)
  find_program(SWIMA_NPM npm)
  if(NOT SWIMA_NODE OR NOT SWIMA_NPM)
    set(SWIMA_NODE FALSE PARENT_SCOPE)
    return()
  endif()
  set(modules ${CMAKE_CURRENT_SOURCE_DIR}/node_modules)
  set(stamp ${modules}/.swima-npm-install.stamp)
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${SWIMA_NPM} install --no-audit --no-fund
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json
    COMMENT "${comment}"
    VERBATIM)
  add_custom_target(${target} ALL DEPENDS ${stamp})
  set(SWIMA_NODE_MODULES ${modules} PARENT_SCOPE)
endfunction()
