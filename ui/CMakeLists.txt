# The editor (`mbm editor`): a GLFW 3.3 window with an OpenGL 3.3 context, panels in Dear ImGui
# 1.86 (Debian's libimgui.a holds the GLFW and OpenGL3 backends), the viewport drawn by
# engine/render. GL is called only here and in engine/render.
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(mbm_ui STATIC editor.cpp scene_view.cpp)
target_include_directories(mbm_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mbm_ui PUBLIC mbm_editor mbm_pictures PRIVATE glfw PkgConfig::IMGUI ${CMAKE_DL_LIBS})
mbm_target_options(mbm_ui)
