# Measurements as files: CSV tables and gnuplot PNG figures (gnuplot-nox at run time). Shared by
# the FDM experiment and the paging report; no dependency on the FDM or the scene.
add_library(fvss_report
  csv_table.cpp
  gnuplot.cpp
)
target_link_libraries(fvss_report PRIVATE fvss_warnings)
target_include_directories(fvss_report PUBLIC ${PROJECT_SOURCE_DIR})
