# The flight without a window: the application's configuration, the aircraft's setup over a
# database, the flight loop, its logs and recorder. OSG-free, so headless runs link no OSG.
fvss_room(fvss_flight FOLDER runtime/flight
  SOURCES
    app_config.cpp control_inputs.cpp flight.cpp flight_log.cpp flight_recorder.cpp flight_setup.cpp
    iso_time.cpp pilot_controls.cpp process_memory.cpp
  USES fvss_formats fvss_fdm fvss_fdm_io fvss_report)
