# Urban canyon 1: medium urban, in the spirit of UrbanNav Tsim Sha Tsui (Hong Kong, 2021-05-17).
# Buildings 15-60 m, streets 20-30 m wide, some trees, a few buses. Keys: docs/scenes.md.
name: urban_canyon_1
origin: {lat_deg: 22.2988, lon_deg: 114.1722, h_m: 10.0}
start_time: {week: 2158, tow_s: 95600.0}
route:
  # A 2.1 km loop (about 270 s a lap at 8 m/s); 600 s of driving.
  waypoints_enu_m:
    - {e: -300, n: -200}
    - {e: 300, n: -200}
    - {e: 300, n: 100}
    - {e: 100, n: 100}
    - {e: 100, n: 250}
    - {e: -300, n: 250}
  loop: true
  cruise_speed_mps: 8.0
  duration_s: 600.0
city:
  layout: route_blocks
  street_width_m: [20, 30]
  block_length_m: [70, 130]
  block_depth_m: [25, 40]
  rows: 2
  back_alley_m: 6.0
  setback_m: 3.0
  lot_frontage_m: [18, 35]
  lot_gap_m: [0, 4]
  fill_probability: 0.9
  height: {distribution: lognormal, mean_m: 32.0, sigma_m: 12.0, min_m: 15.0, max_m: 60.0}
  shapes: {rectangle: 0.5, l_shape: 0.2, chamfered: 0.15, polygon: 0.15}
  podium: {probability: 0.3, height_m: [8, 16], tower_inset_m: [3, 6]}
  glass_probability: 0.25
  trees: {spacing_m: 15.0, probability: 0.35, crown_radius_m: [1.5, 2.5], crown_height_m: [3, 5],
          trunk_height_m: [2.5, 3.5]}
  vehicles: {parked_buses: 1, parked_trucks: 1, moving_buses: 2, moving_trucks: 1,
             moving_speed_mps: [5, 8]}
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
seeds: {city: 1, gnss: 101, base: 102, lidar: 103, imu: 104}
