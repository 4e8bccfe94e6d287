find_package(GTest REQUIRED)
include(GoogleTest)

# GL-free unit tests: no context needed.
file(GLOB EASEL_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(easel_unit_tests ${EASEL_UNIT_TESTS})
target_link_libraries(easel_unit_tests PRIVATE easel_model GTest::gtest_main)
target_compile_definitions(easel_unit_tests PRIVATE EASEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
easel_target_warnings(easel_unit_tests)
gtest_discover_tests(easel_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_test(NAME model_is_gl_free
         COMMAND ${CMAKE_COMMAND} -DROOT=${EASEL_SOURCE_DIR}/core -P ${EASEL_SOURCE_DIR}/cmake/CheckGlFree.cmake)
