# The exports opened in the tools people use: the Khronos glTF validator, CesiumJS in headless
# Chromium (tests/web, npm packages that `make deps` installs), PROJ's own command-line
# transformation, and osgviewer under Xvfb.
fvss_add_test(client_tests
  SOURCES tileset_client_test.cpp osgviewer_client_test.cpp client_support.cpp
  LIBS fvss_formats fvss_osg nlohmann_json::nlohmann_json XVFB LABELS slow)
add_dependencies(client_tests fvss-db)
