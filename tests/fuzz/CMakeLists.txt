# In-process fuzz harnesses (libFuzzer), one per parser: tests/fuzz/fuzz_<parser>.cpp, picked up by a glob.
# Configured only with -DEASEL_FUZZ=ON and clang (Debian's clang-14 + libfuzzer-14-dev); the top-level
# CMakeLists then builds the model with -fsanitize=fuzzer-no-link,address,undefined and nothing else.
# `bash third_party/bootstrap.sh fuzz [SECONDS]` builds the target easel_fuzzers and runs every harness.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
add_custom_target(easel_fuzzers)
foreach(src ${fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE easel_model)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  easel_target_warnings(${name})
  add_dependencies(easel_fuzzers ${name})
endforeach()

# Seeds the project makes itself (a small scene with Easel's extension as .gltf + .bin and .glb, its
# extension objects): written by easel_fuzz_seeds into the build folder's seeds/.
add_executable(easel_fuzz_seeds ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.cpp)
target_include_directories(easel_fuzz_seeds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(easel_fuzz_seeds PRIVATE easel_model)
target_link_options(easel_fuzz_seeds PRIVATE -fsanitize=address,undefined)
easel_target_warnings(easel_fuzz_seeds)
add_dependencies(easel_fuzzers easel_fuzz_seeds)
