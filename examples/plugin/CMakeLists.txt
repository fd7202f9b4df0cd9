# The example plugin (docs/extending.md), built where `--plugin roads.so`
# finds it: <build>/lib/hpn/plugins, beside the hpn executable's ../lib.
add_library(hpn_roads_plugin MODULE roads_plugin.cc)
target_include_directories(hpn_roads_plugin PRIVATE ${PROJECT_BINARY_DIR}/include)
set_target_properties(hpn_roads_plugin PROPERTIES PREFIX "" OUTPUT_NAME roads
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/hpn/plugins)
install(TARGETS hpn_roads_plugin LIBRARY DESTINATION lib/hpn/plugins)
