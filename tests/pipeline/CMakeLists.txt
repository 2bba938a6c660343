fvss_add_test(pipeline_tests
  SOURCES convert_test.cpp detail_test.cpp formats_test.cpp gdal_sources_test.cpp mosaic_test.cpp surface_test.cpp
          synth_test.cpp test_rasters.cpp
  LIBS fvss_pipeline GDAL::GDAL)
add_dependencies(pipeline_tests fvss-db)
