# cmake -DSOURCE_DIR=repo -P third_party_includes.cmake
# The third-party headers each room may include, for the libraries whose headers are on the
# default include path (OSG, assimp, CGAL, CLI11), so the compiler cannot refuse them itself.
# CGAL is the mesher's and the features' (pipeline/mesh, pipeline/features), and only in their
# .cpp files: no header of any room includes it, so its templates compile in two files only.
# Fails listing every include a room may not have.
set(rules
  "formats|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|osgSim|assimp|CGAL|CLI|gdal|ogr|cpl_|Eigen"
  "pipeline/common|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CGAL|CLI|gdal|ogr|cpl_"
  "pipeline/plan|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CGAL|CLI|gdal|ogr|cpl_"
  "pipeline/mesh|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CLI|gdal|ogr|cpl_"
  "pipeline/features|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CLI|gdal|ogr|cpl_"
  "pipeline/surface|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CGAL|CLI|gdal|ogr|cpl_"
  "pipeline/assembly|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CGAL|CLI|gdal|ogr|cpl_"
  "pipeline/check|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CGAL|CLI|gdal|ogr|cpl_"
  "pipeline/ingest|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CGAL|CLI"
  "pipeline/truth|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CGAL|CLI"
  "pipeline/texture|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CGAL|CLI"
  "pipeline/culture|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CGAL|CLI"
  "pipeline/visual|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CGAL|CLI"
  "pipeline/model|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|CGAL|CLI"
  "pipeline/export|assimp|CGAL|CLI|gdal|ogr|cpl_"
  "runtime/fdm|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CGAL|CLI|gdal|ogr|cpl_|nlohmann"
  "runtime/fdm_io|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CGAL|CLI|gdal|ogr|cpl_"
  "runtime/report|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CGAL|CLI|gdal|ogr|cpl_"
  "runtime/paging|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CGAL|CLI|gdal|ogr|cpl_"
  "runtime/flight|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CGAL|CLI|gdal|ogr|cpl_"
  "runtime/measure|osg|osgDB|osgUtil|osgViewer|osgGA|osgText|assimp|CGAL|CLI|gdal|ogr|cpl_"
  "runtime/scene|assimp|CGAL|CLI|gdal|ogr|cpl_"
  "runtime/terrain|assimp|CGAL|CLI|gdal|ogr|cpl_"
  "runtime/app|assimp|CGAL|gdal|ogr|cpl_")
set(violations "")
file(GLOB_RECURSE headers ${SOURCE_DIR}/formats/*.h ${SOURCE_DIR}/pipeline/*.h ${SOURCE_DIR}/runtime/*.h)
foreach(file IN LISTS headers)
  file(STRINGS ${file} lines REGEX "^#include [<\"]CGAL[/._a-zA-Z0-9]*[>\"]")
  foreach(line IN LISTS lines)
    file(RELATIVE_PATH rel ${SOURCE_DIR} ${file})
    list(APPEND violations "${rel}: ${line} (CGAL only in .cpp files)")
  endforeach()
endforeach()
set(rooms_checked 0)
foreach(rule IN LISTS rules)
  string(REPLACE "|" ";" parts "${rule}")
  list(POP_FRONT parts room)
  list(JOIN parts "|" forbidden)
  file(GLOB files ${SOURCE_DIR}/${room}/*.h ${SOURCE_DIR}/${room}/*.cpp)
  if(NOT files)
    message(FATAL_ERROR "third_party_includes: no sources in ${room} (a room was renamed: update the rules)")
  endif()
  math(EXPR rooms_checked "${rooms_checked} + 1")
  foreach(file IN LISTS files)
    file(STRINGS ${file} lines REGEX "^#include [<\"](${forbidden})[/._a-zA-Z0-9]*[>\"]")
    foreach(line IN LISTS lines)
      file(RELATIVE_PATH rel ${SOURCE_DIR} ${file})
      list(APPEND violations "${rel}: ${line}")
    endforeach()
  endforeach()
endforeach()
if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "third-party includes a room may not have:\n  ${text}")
endif()
message(STATUS "third_party_includes: ${rooms_checked} rooms, no forbidden third-party include")
