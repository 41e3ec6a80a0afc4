// The one source of orfield_test_pch (tests/CMakeLists.txt), the target that owns the test
// programs' precompiled header; its main() comes from GoogleTest (no tests here).
