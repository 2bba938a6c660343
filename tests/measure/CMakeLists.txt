# Headless paging measurement (fvss-fly --headless): over databases the tests build themselves.
fvss_add_test(measure_tests SOURCES route_file_test.cpp headless_test.cpp soak_test.cpp process_memory_test.cpp test_databases.cpp LIBS fvss_measure)
add_dependencies(measure_tests fvss-fly fvss-db)
fvss_add_test(measure_route_tests SOURCES shipped_routes_test.cpp test_databases.cpp LIBS fvss_measure LABELS slow)
add_dependencies(measure_route_tests fvss-db)
