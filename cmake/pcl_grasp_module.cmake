# pcl_grasp_add_module(<name> SOURCES ... [DEPENDS ...])
# SHARES_HEADERS: the include dir is installed by another module of the same folder.
# Builds library pcl_grasp_<name> (exported as pcl_grasp::<name>) from <dir>/src with public headers
# in <dir>/include, and records it for the umbrella target.
function(pcl_grasp_add_module name)
  cmake_parse_arguments(ARG "SHARES_HEADERS" "INCLUDE_DIR" "SOURCES;DEPENDS" ${ARGN})
  if(NOT ARG_INCLUDE_DIR)
    set(ARG_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/include")
  endif()
  set(target pcl_grasp_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(pcl_grasp::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} VERSION ${PROJECT_VERSION}
                                             SOVERSION ${PROJECT_VERSION_MAJOR})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${ARG_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_link_libraries(${target} PUBLIC ${ARG_DEPENDS})
  install(TARGETS ${target} EXPORT pcl_grasp_targets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  if(NOT ARG_SHARES_HEADERS)
    install(DIRECTORY ${ARG_INCLUDE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
  set_property(GLOBAL APPEND PROPERTY PCL_GRASP_MODULES ${target})
endfunction()
