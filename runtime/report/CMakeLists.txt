# Measurements as files: CSV tables and gnuplot PNG figures (gnuplot-nox at run time). Shared by
# the FDM experiment and the paging report; no dependency on the FDM or the scene.
fvss_room(fvss_report FOLDER runtime/report
  SOURCES csv_table.cpp gnuplot.cpp
  USES fvss_formats)
