# easel_ui: ImGui panels. No OpenGL calls: textures arrive as ImTextureID.
file(GLOB EASEL_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(EASEL_UI_SOURCES)
  add_library(easel_ui STATIC ${EASEL_UI_SOURCES})
  target_include_directories(easel_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(easel_ui PUBLIC easel_model PkgConfig::IMGUI)
  easel_target_warnings(easel_ui)
endif()
