# geometry: the 2-D world model. Eigen for poses, CGAL for region algebra
# (region.cc only), FCL for collision (collision.cc), OMPL for motion
# planning (motion.cc). CGAL is compiled optimised even in test builds.
add_library(hpn_geometry types.cc grid.cc region.cc collision.cc motion.cc svg.cc)
target_link_libraries(hpn_geometry PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL fcl hpn_ompl)
# CGAL's headers trip GCC 12's -Wmaybe-uninitialized (a false positive in Epic_converter).
set_source_files_properties(region.cc PROPERTIES COMPILE_OPTIONS "-O2;-Wno-maybe-uninitialized")
if(HPN_SANITIZE)
  # UBSan reports CGAL's own arrangement iterators (a static downcast of
  # face handles); keep AddressSanitizer there, drop UBSan for this file only.
  set_source_files_properties(region.cc PROPERTIES COMPILE_OPTIONS
    "-O2;-Wno-maybe-uninitialized;-fno-sanitize=undefined")
endif()

if(BUILD_TESTING)
  add_executable(geometry_test geometry_test.cc)
  target_link_libraries(geometry_test PRIVATE hpn_geometry GTest::gtest_main)
  gtest_discover_tests(geometry_test DISCOVERY_TIMEOUT 60)
endif()
