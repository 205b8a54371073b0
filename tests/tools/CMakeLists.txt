canyon_test(cli_test SOURCES cli_test.cc oracle_test.cc DEPS canyon_core)
add_dependencies(cli_test canyon)
