# ir: the compiled module, its text dump and its verifier. Depends on nothing.
add_library(hpn_ir types.cc module.cc dump.cc verify.cc)
target_include_directories(hpn_ir PUBLIC ${PROJECT_SOURCE_DIR})
