# python: the `hpn` Python package (docs/extending.md): the pybind11
# extension hpn._hpn beside python/hpn/__init__.py, laid out in
# <build>/python so that PYTHONPATH=<build>/python imports it, and installed
# into the interpreter's platform-specific site folder by `cmake --install`.
pybind11_add_module(hpn_python MODULE NO_EXTRAS module.cc bridge.cc py_world.cc registration.cc)
set_target_properties(hpn_python PROPERTIES OUTPUT_NAME _hpn
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/hpn)
target_link_libraries(hpn_python PRIVATE hpn_cli)
# Copied when configuring, which CMake repeats whenever the file changes.
configure_file(hpn/__init__.py ${PROJECT_BINARY_DIR}/python/hpn/__init__.py COPYONLY)
# The interpreter the extension is built for, as that interpreter describes
# itself; hpn/__init__.py compares it with the one importing it, so another
# interpreter gets an ImportError naming this one instead of an obscure one.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
    "import platform, sys, sysconfig; print(repr(sys.executable), repr(sys.base_prefix), repr(platform.python_version()), repr(sysconfig.get_config_var('SOABI') or ''), sep='\\n')"
  OUTPUT_VARIABLE _hpn_python_self OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _hpn_python_rc)
if(NOT _hpn_python_rc EQUAL 0)
  message(FATAL_ERROR "${Python_EXECUTABLE} could not describe itself: ${_hpn_python_rc}")
endif()
string(REPLACE "\n" ";" _hpn_python_self "${_hpn_python_self}")
list(GET _hpn_python_self 0 HPN_BUILT_EXECUTABLE)
list(GET _hpn_python_self 1 HPN_BUILT_BASE_PREFIX)
list(GET _hpn_python_self 2 HPN_BUILT_VERSION)
list(GET _hpn_python_self 3 HPN_BUILT_SOABI)
configure_file(hpn/_build.py.in ${PROJECT_BINARY_DIR}/python/hpn/_build.py @ONLY)
# Relative to the install prefix, where Debian's interpreter looks
# (/usr/local/lib/python3.11/dist-packages for the default prefix).
if(NOT HPN_PYTHON_INSTALL_DIR)
  set(HPN_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
install(TARGETS hpn_python LIBRARY DESTINATION ${HPN_PYTHON_INSTALL_DIR}/hpn)
install(FILES hpn/__init__.py ${PROJECT_BINARY_DIR}/python/hpn/_build.py DESTINATION ${HPN_PYTHON_INSTALL_DIR}/hpn)
