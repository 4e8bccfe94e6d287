find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file, so that each area builds and runs on its own.
# unit/: GL-free tests (no context). gpu/: headless EGL tests. ui/: editor smoke tests under Xvfb.
function(easel_add_test_dir dir label libs)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/test_*.cpp)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ${libs} GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE EASEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                               EASEL_BINARY_DIR="${CMAKE_BINARY_DIR}")
    easel_target_warnings(${name})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${label} TIMEOUT 600)
  endforeach()
endfunction()

easel_add_test_dir(unit unit easel_model)
# Reads EXR files raw (readImage replaces non-finite values) to see what the writer stored.
target_link_libraries(test_image_write PRIVATE PkgConfig::OIIO)
target_link_libraries(test_colour_exr PRIVATE PkgConfig::OIIO)

add_test(NAME model_is_gl_free
         COMMAND ${CMAKE_COMMAND} -DROOT=${EASEL_SOURCE_DIR}/core -P ${EASEL_SOURCE_DIR}/core/CheckGlFree.cmake)
set_tests_properties(model_is_gl_free PROPERTIES LABELS unit)
add_test(NAME core_dependency_order
         COMMAND ${CMAKE_COMMAND} -DROOT=${EASEL_SOURCE_DIR}/core -P ${EASEL_SOURCE_DIR}/core/CheckCoreOrder.cmake)
set_tests_properties(core_dependency_order PROPERTIES LABELS unit)
# The check itself must fail on a tree where a lower folder includes a higher one (scene -> style).
add_test(NAME core_dependency_order_refuses_upward_include
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/data/core_order_violation
                 -P ${EASEL_SOURCE_DIR}/core/CheckCoreOrder.cmake)
set_tests_properties(core_dependency_order_refuses_upward_include
                     PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "scene/upward.h: #include \"style/param.h\"")

if(TARGET easel_render)
  add_library(easel_gpu_testing STATIC ${CMAKE_CURRENT_SOURCE_DIR}/gpu/gpu_fixture.cpp)
  target_include_directories(easel_gpu_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gpu)
  target_link_libraries(easel_gpu_testing PUBLIC easel_render GTest::gtest)
  easel_target_warnings(easel_gpu_testing)
  easel_add_test_dir(gpu gpu easel_gpu_testing)
endif()

# Editor smoke tests and command-line tests: they run the easel executable (a display is needed).
easel_add_test_dir(ui ui easel_model)
# Checks colour transforms against OpenColorIO's own processors and reads EXR parts raw.
target_link_libraries(test_cli_delivery PRIVATE PkgConfig::OCIO PkgConfig::OIIO)
foreach(t test_editor_smoke test_editor_workflow test_cli_sequence test_cli_bench test_viewport_render
          test_cli_delivery)
  if(TARGET ${t})
    add_dependencies(${t} easel)
  endif()
endforeach()

if(EASEL_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
  foreach(src ${bench_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE easel_model benchmark::benchmark_main)
    easel_target_warnings(${name})
  endforeach()
endif()

# The benchmark scene (>= 288,800 triangles) for `easel bench`: docs/performance.md.
add_executable(easel_make_bench_scene ${CMAKE_CURRENT_SOURCE_DIR}/bench/make_bench_scene.cpp)
target_link_libraries(easel_make_bench_scene PRIVATE easel_model)
easel_target_warnings(easel_make_bench_scene)

# The Python module (app/python): pytest, when the module is built (not under EASEL_SANITIZE).
if(TARGET easel_python)
  add_subdirectory(python)
endif()

# The render farm on a throwaway loopback Slurm cluster (tests/farm/): skipped (exit 77) without Slurm or
# munge, or when not run as root.
add_test(NAME farm_loopback COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm/test_farm.sh ${CMAKE_BINARY_DIR}/app/easel)
set_tests_properties(farm_loopback PROPERTIES LABELS farm SKIP_RETURN_CODE 77 TIMEOUT 900)
