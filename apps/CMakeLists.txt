# One file per program: pcl_grasp_<verb>.cpp. Apps are thin: parse arguments, call the library,
# print one line per error and exit non-zero.
file(GLOB app_support_sources CONFIGURE_DEPENDS support/*.cpp)
add_library(pcl_grasp_app_support STATIC ${app_support_sources})
target_include_directories(pcl_grasp_app_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
find_package(Boost REQUIRED COMPONENTS program_options)
target_link_libraries(pcl_grasp_app_support PUBLIC pcl_grasp Boost::program_options)

file(GLOB app_sources CONFIGURE_DEPENDS pcl_grasp_*.cpp)
add_custom_target(pcl_grasp_apps_marker)
foreach(source ${app_sources})
  get_filename_component(app ${source} NAME_WE)
  # pcl_grasp_features is also the features library's target: such an app gets the target name
  # <app>_app and keeps its program name.
  set(target ${app})
  if(TARGET ${app})
    set(target ${app}_app)
  endif()
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE pcl_grasp_app_support)
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${app}
                                             RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  add_dependencies(pcl_grasp_apps_marker ${target})
endforeach()
