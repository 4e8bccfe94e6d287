# easel_model: the GL-free model (scene, paint, style, io, edit). It links no OpenGL, EGL, GLFW or ImGui,
# and core/CheckGlFree.cmake (run at configure time and as a test) fails the build if one of its files
# includes their headers.
file(GLOB_RECURSE EASEL_MODEL_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/paint/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/style/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/metrics/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/edit/*.cpp)
add_library(easel_model STATIC ${EASEL_MODEL_SOURCES})
target_include_directories(easel_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(easel_model PUBLIC glm::glm nlohmann_json::nlohmann_json easel_openmesh
                                  PRIVATE easel_tinygltf PkgConfig::OIIO PkgConfig::OCIO PkgConfig::DRACO PkgConfig::OPENEXR)
target_compile_definitions(easel_model PUBLIC GLM_ENABLE_EXPERIMENTAL EASEL_SOURCE_DIR="${EASEL_SOURCE_DIR}")
easel_target_warnings(easel_model)

set(EASEL_GL_FREE_DIRS scene paint style io metrics edit)
include(${CMAKE_CURRENT_SOURCE_DIR}/CheckGlFree.cmake)
easel_check_gl_free("${CMAKE_CURRENT_SOURCE_DIR}" "${EASEL_GL_FREE_DIRS}")

# One direction of dependency inside core/ (the order is written once, in core/CheckCoreOrder.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/CheckCoreOrder.cmake)
easel_check_core_order("${CMAKE_CURRENT_SOURCE_DIR}")

# easel_render: the only code that speaks OpenGL (gpu/) and the renderer built on it (render/).
file(GLOB_RECURSE EASEL_RENDER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/gpu/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
add_library(easel_render STATIC ${EASEL_RENDER_SOURCES})
target_include_directories(easel_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(easel_render PUBLIC easel_model easel_glad PRIVATE OpenGL::EGL PkgConfig::GLFW PkgConfig::OIIO)
easel_target_warnings(easel_render)
