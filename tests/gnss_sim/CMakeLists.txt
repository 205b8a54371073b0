canyon_test(gnss_sim_test
  SOURCES gnss_receiver_sim_test.cc signal_paths_test.cc glonass_sim_test.cc multi_frequency_test.cc
          lock_tracker_test.cc
  DEPS canyon_sensors
)
canyon_test(gnss_peer_test
  SOURCES rtklib_open_sky_test.cc
  DEPS canyon_core
  LABELS validation
  TIMEOUT 1200
)
add_dependencies(gnss_peer_test canyon)
canyon_test(gnss_multifreq_peer_test
  SOURCES multi_frequency_e2e_test.cc
  DEPS canyon_core
  LABELS validation
  TIMEOUT 1800
)
add_dependencies(gnss_multifreq_peer_test canyon)
