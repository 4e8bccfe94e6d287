# easel_headless: everything of the app but the editor window and main(): the command line (options),
# `easel render` and its sequences, bench, info, convert, farm, docs, thumbnails, File > Render's job. The
# `easel` executable and the Python module (app/python) link the same code.
file(GLOB EASEL_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB EASEL_EDITOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/editor_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/synthetic_input.cpp)
set(EASEL_HEADLESS_SOURCES ${EASEL_APP_SOURCES})
list(REMOVE_ITEM EASEL_HEADLESS_SOURCES ${EASEL_EDITOR_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
if(EASEL_APP_SOURCES)
  # The version and git commit (app/version.h), regenerated at every build.
  set(EASEL_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/easel_version.h)
  add_custom_target(easel_version
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${EASEL_SOURCE_DIR} -DOUT=${EASEL_VERSION_HEADER}
            -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
    BYPRODUCTS ${EASEL_VERSION_HEADER})
  add_library(easel_headless STATIC ${EASEL_HEADLESS_SOURCES})
  add_dependencies(easel_headless easel_version)
  target_include_directories(easel_headless PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(easel_headless PRIVATE ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(easel_headless PUBLIC easel_render)
  easel_target_warnings(easel_headless)
  if(EASEL_BUILD_PYTHON)
    set_target_properties(easel_headless PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()

  # The editor window; scripts post real X input events to it through XTEST (synthetic_input.*).
  add_executable(easel ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${EASEL_EDITOR_SOURCES})
  target_link_libraries(easel PRIVATE easel_headless easel_render easel_ui easel_imgui_backends PkgConfig::XTST)
  easel_target_warnings(easel)
endif()

if(EASEL_BUILD_PYTHON)
  add_subdirectory(python)
endif()
