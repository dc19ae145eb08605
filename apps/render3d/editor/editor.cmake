# The web editor (`render3d edit`), compiled into render3d_cli: the server, and the page's
# files embedded as byte arrays (no files to install beside the binary).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json 3 CONFIG REQUIRED)

set(R3D_EDITOR_PAGE
  ${CMAKE_CURRENT_SOURCE_DIR}/editor/page/index.html
  ${CMAKE_CURRENT_SOURCE_DIR}/editor/page/editor.css
  ${CMAKE_CURRENT_SOURCE_DIR}/editor/page/source_model.js
  ${CMAKE_CURRENT_SOURCE_DIR}/editor/page/view_math.js
  ${CMAKE_CURRENT_SOURCE_DIR}/editor/page/editor.js
  ${CMAKE_CURRENT_SOURCE_DIR}/editor/page/image_tools.js
  ${CMAKE_CURRENT_SOURCE_DIR}/editor/page/start.js)
set(R3D_EDITOR_ASSETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/editor_assets.cpp)
add_custom_command(OUTPUT ${R3D_EDITOR_ASSETS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${R3D_EDITOR_ASSETS_CPP} "-DFILES=${R3D_EDITOR_PAGE}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/editor/embed_assets.cmake
  DEPENDS ${R3D_EDITOR_PAGE} ${CMAKE_CURRENT_SOURCE_DIR}/editor/embed_assets.cmake
  COMMENT "Embedding the editor's page"
  VERBATIM)

target_sources(render3d_cli PRIVATE
  editor/editor_server.cpp
  editor/editor_session.cpp
  ${R3D_EDITOR_ASSETS_CPP})
target_include_directories(render3d_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/editor)
target_link_libraries(render3d_cli PRIVATE nlohmann_json::nlohmann_json)
# The HTTP server in a plugin (editor/http_server.h): httplib and OpenSSL load only for `edit`.
r3d_add_plugin(render3d_http render3d_cli editor/http_plugin.cpp)
target_link_libraries(render3d_http PRIVATE PkgConfig::HTTPLIB)
