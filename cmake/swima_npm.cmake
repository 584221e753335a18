# npm packages installed at build time, and the Node tests that use them.
#
# swima_npm_install(TARGET DIR COMMENT): `npm install` in DIR (its package.json) into
# DIR/node_modules, when that is missing or package.json changed, as the ALL target TARGET.
# Defines no target when npm is missing (the caller tests `if(TARGET ...)`).
function(swima_npm_install target dir comment)
  find_program(SWIMA_NPM npm)
  if(NOT SWIMA_NPM)
    return()
  endif()
  set(stamp ${dir}/node_modules/.swima-npm-install.stamp)
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${SWIMA_NPM} install --no-audit --no-fund
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    WORKING_DIRECTORY ${dir}
    DEPENDS ${dir}/package.json
    COMMENT "${comment}"
    VERBATIM)
  add_custom_target(${target} ALL DEPENDS ${stamp})
endfunction()

# swima_node_shell_tests(NPM_TARGET COMMENT TESTS NAME SCRIPT [NAME SCRIPT ...]): the npm
# packages of the calling test folder installed (swima_npm_install), then one test per NAME:
#   bash SCRIPT SWARM MISSIONS_DIR NODE NODE_MODULES
# with SCRIPT in the calling folder, each serial (they run whole missions) with 300 s. Without
# node or npm no test is registered, and the configure log says so.
function(swima_node_shell_tests npm_target comment)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "TESTS")
  find_program(SWIMA_NODE node)
  swima_npm_install(${npm_target} ${CMAKE_CURRENT_SOURCE_DIR} "${comment}")
  file(RELATIVE_PATH folder ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  if(NOT SWIMA_NODE OR NOT TARGET ${npm_target})
    message(STATUS "${folder}: node or npm missing; no Node tests here")
    return()
  endif()
  set(names "")
  while(arg_TESTS)
    list(POP_FRONT arg_TESTS name script)
    add_test(NAME ${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:swarm>
                     ${CMAKE_SOURCE_DIR}/missions ${SWIMA_NODE}
                     ${CMAKE_CURRENT_SOURCE_DIR}/node_modules)
    list(APPEND names ${name})
  endwhile()
  set_tests_properties(${names} PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endfunction()
