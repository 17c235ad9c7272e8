# pcl_grasp_add_module(<name> SOURCES ... [DEPENDS ...])
# Called from a module's own folder: builds library pcl_grasp_<name> (exported as pcl_grasp::<name>)
# from the listed sources, with the public headers of <folder>/include (include/pcl_grasp/<name>/),
# and records it for the umbrella target.
function(pcl_grasp_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  set(target pcl_grasp_${name})
  set(include_dir "${CMAKE_CURRENT_SOURCE_DIR}/include")
  if(NOT IS_DIRECTORY "${include_dir}/pcl_grasp/${name}")
    message(FATAL_ERROR "module ${name}: its headers belong in ${include_dir}/pcl_grasp/${name}")
  endif()
  add_library(${target} ${ARG_SOURCES})
  add_library(pcl_grasp::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} VERSION ${PROJECT_VERSION}
                                             SOVERSION ${PROJECT_VERSION_MAJOR})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${include_dir}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_link_libraries(${target} PUBLIC ${ARG_DEPENDS})
  install(TARGETS ${target} EXPORT pcl_grasp_targets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${include_dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY PCL_GRASP_MODULES ${target})
endfunction()
