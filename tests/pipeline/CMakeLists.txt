fvss_add_test(pipeline_tests
  SOURCES gdal_sources_test.cpp surface_test.cpp test_rasters.cpp
  LIBS fvss_pipeline GDAL::GDAL)
