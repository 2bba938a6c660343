# Headless measurement of paging and memory (fvss-fly --headless): the pager and the flight, no
# window, no GL and no OpenSceneGraph.
fvss_room(fvss_measure FOLDER runtime/measure
  SOURCES
    flown_motion.cpp headless_command.cpp headless_flight.cpp headless_report.cpp headless_run.cpp
    paging_plots.cpp recorded_motion.cpp route_file.cpp soak_report.cpp
  USES fvss_formats fvss_fdm_io fvss_flight fvss_paging fvss_report)
