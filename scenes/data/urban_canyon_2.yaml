# Urban canyon 2: deep urban, taller and denser than urban canyon 1 (UrbanNav's harder
# sequence): buildings 40-150 m, streets 12-20 m, dense trees, double-decker buses.
# Keys: docs/scenes.md.
name: urban_canyon_2
origin: {lat_deg: 22.2988, lon_deg: 114.1722, h_m: 10.0}
start_time: {week: 2158, tow_s: 95600.0}
route:
  # A 1.8 km loop with more corners (about 260 s a lap at 7 m/s); 600 s of driving.
  waypoints_enu_m:
    - {e: -250, n: -150}
    - {e: 150, n: -150}
    - {e: 150, n: -20}
    - {e: 300, n: -20}
    - {e: 300, n: 200}
    - {e: 0, n: 200}
    - {e: 0, n: 80}
    - {e: -250, n: 80}
  loop: true
  cruise_speed_mps: 7.0
  duration_s: 600.0
city:
  layout: route_blocks
  street_width_m: [12, 20]
  block_length_m: [60, 110]
  block_depth_m: [25, 40]
  rows: 2
  back_alley_m: 5.0
  setback_m: 3.0
  lot_frontage_m: [15, 30]
  lot_gap_m: [0, 2]
  fill_probability: 0.95
  height: {distribution: lognormal, mean_m: 80.0, sigma_m: 30.0, min_m: 40.0, max_m: 150.0}
  shapes: {rectangle: 0.45, l_shape: 0.2, chamfered: 0.2, polygon: 0.15}
  podium: {probability: 0.6, height_m: [10, 25], tower_inset_m: [3, 6]}
  glass_probability: 0.45
  trees: {spacing_m: 9.0, probability: 0.8, crown_radius_m: [1.8, 2.8], crown_height_m: [3.5, 6],
          trunk_height_m: [3.0, 4.5]}
  vehicles: {parked_buses: 4, parked_trucks: 2, moving_buses: 4, moving_trucks: 2,
             moving_speed_mps: [4, 7]}
sensors:
  # Imperfections the estimators do not know (docs/physics.md): antenna phase-centre offset
  # and variation, a 1 us time-tag offset, a few-cm survey error of the base coordinate.
  # cn0_zenith_dbhz: the line-of-sight C/N0 level of UrbanNav's vehicle M8T, measured on the
  # real 2021 TST file (90th percentile 37-42 dB-Hz at 60-80 deg elevation; docs/physics.md).
  gnss: {rate_hz: 10.0, model: ublox_m8t, cn0_zenith_dbhz: 40.0, lever_arm_body_m: [0.0, 0.86, -0.31],
         pco_body_m: [0.003, -0.002, 0.045], pcv_amplitude_m: 0.005, time_tag_offset_s: 1.0e-6}
  base: {rate_hz: 10.0, p_antenna_enu_m: [3000.0, 1500.0, 15.0],
         survey_error_enu_m: [0.012, -0.008, 0.02]}
  lidar: {rate_hz: 10.0, model: hdl32e, p_lidar_in_body_m: [0.0, 0.0, 0.28]}
  imu: {rate_hz: 100.0, model: mti10}
seeds: {city: 2, gnss: 201, base: 202, lidar: 203, imu: 204}
