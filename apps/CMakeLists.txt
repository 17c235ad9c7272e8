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
  add_executable(${app} ${source})
  target_link_libraries(${app} PRIVATE pcl_grasp_app_support)
  set_target_properties(${app} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_compile_options(${app} PRIVATE -Wall -Wextra)
  install(TARGETS ${app} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  add_dependencies(pcl_grasp_apps_marker ${app})
endforeach()
