# orfield_test_pch: owns the precompiled header that every test program reuses (GoogleTest and
# the framework's third-party headers, ORFIELD_PCH): built once, not parsed once per test
# source. An executable like the test programs, so that its flags (-fPIE) match theirs. Added by
# the top-level CMakeLists.txt before plugins/, whose plugin tests reuse it too.
if(ORFIELD_PCH)
  add_executable(orfield_test_pch test_pch.cpp)
  target_link_libraries(orfield_test_pch PRIVATE orfield::framework GTest::gtest_main GTest::gmock)
  orfield_set_warnings(orfield_test_pch)
  target_precompile_headers(orfield_test_pch PRIVATE <gtest/gtest.h> ${ORFIELD_PCH_HEADERS})
endif()
