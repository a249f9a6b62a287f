# The scale-out layer (bench/scale_out.py) tested end to end on a LocalCluster. Python, in the bench venv
# that `make bench` uses (<build>/bench-venv); the fixture creates or completes it first, so a missing
# venv is built, and a venv that cannot be built fails the fixture (and ctest reports the test not run).
set(tt_bench_venv ${PROJECT_BINARY_DIR}/bench-venv)
add_test(NAME bench_venv COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_venv.sh ${tt_bench_venv})
set_tests_properties(bench_venv PROPERTIES FIXTURES_SETUP bench_venv TIMEOUT 600)
add_test(NAME scale_out_test
         COMMAND ${tt_bench_venv}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/scale_out_test.py
                 --tracer $<TARGET_FILE:tracer> --scratch ${PROJECT_BINARY_DIR}/tests/scale_out)
set_tests_properties(scale_out_test PROPERTIES FIXTURES_REQUIRED bench_venv TIMEOUT 300)
