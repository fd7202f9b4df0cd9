# python: the `hpn` Python package (docs/extending.md): the pybind11
# extension hpn._hpn beside python/hpn/__init__.py, laid out in
# <build>/python so that PYTHONPATH=<build>/python imports it, and installed
# into the interpreter's platform-specific site folder by `cmake --install`.
pybind11_add_module(hpn_python MODULE NO_EXTRAS module.cc bridge.cc py_world.cc)
set_target_properties(hpn_python PROPERTIES OUTPUT_NAME _hpn
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/hpn)
target_link_libraries(hpn_python PRIVATE hpn_cli)
add_custom_command(TARGET hpn_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/hpn/__init__.py
    ${PROJECT_BINARY_DIR}/python/hpn/__init__.py)
# Relative to the install prefix, where Debian's interpreter looks
# (/usr/local/lib/python3.11/dist-packages for the default prefix).
if(NOT HPN_PYTHON_INSTALL_DIR)
  set(HPN_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
install(TARGETS hpn_python LIBRARY DESTINATION ${HPN_PYTHON_INSTALL_DIR}/hpn)
install(FILES hpn/__init__.py DESTINATION ${HPN_PYTHON_INSTALL_DIR}/hpn)
