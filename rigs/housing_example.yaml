# A test rig for housings and speed-dependent bearings (not a published case): a
# uniform shaft with one central disk; the left bearing sits in a housing on soft
# springs (the kind of support an actuator pushes on), the right bearing is a
# fluid-film-like bearing whose stiffness and damping rise with speed and which has
# cross-coupled stiffness. Numbers are round values of a realistic size.
name: Housing and speed-dependent bearing example
description: 0.8 m shaft, one disk, bearing b1 in a housing, bearing b2 speed-dependent
beam: timoshenko

materials:
  steel: {E: 2.11e11, nu: 0.3, rho: 7810.0}

shaft:
  - {length: 0.8, od: 0.04, material: steel, elements: 8}

disks:
  - {name: d1, x: 0.4, od: 0.25, id: 0.04, width: 0.03, material: steel}

bearings:
  - name: b1
    x: 0.0
    kxx: 5.0e7
    kyy: 5.0e7
    cxx: 200.0
    cyy: 200.0
    housing: {mass: 2.5, kxx: 2.0e6, kyy: 3.0e6, cxx: 150.0, cyy: 150.0}
  - name: b2
    x: 0.8
    kxx: {speed_rpm: [0, 3000, 6000, 9000], value: [2.0e7, 2.4e7, 3.0e7, 3.8e7]}
    kyy: {speed_rpm: [0, 3000, 6000, 9000], value: [2.5e7, 2.9e7, 3.5e7, 4.3e7]}
    kxy: {speed_rpm: [0, 9000], value: [0.0, 6.0e6]}
    kyx: {speed_rpm: [0, 9000], value: [0.0, -6.0e6]}
    cxx: {speed_rpm: [0, 9000], value: [800.0, 500.0]}
    cyy: {speed_rpm: [0, 9000], value: [800.0, 500.0]}

imbalance:
  - {x: 0.4, amount: 2.0e-5, phase_deg: 0}

sensors:
  - {name: px, x: 0.4, direction: x, gain: 7874.0}     # 200 mV/mil proximity probe, in V/m
  - {name: py, x: 0.4, direction: y, gain: 7874.0}
  - {name: hx, on: housing:b1, direction: x}

analysis:
  modes: {speed_rpm: 3000, count: 8}
  campbell: {start_rpm: 0, stop_rpm: 9000, points: 91}
  sweep: {start_rpm: 0, stop_rpm: 9000, points: 901}
  # --- what `rotorsim report` and `runup` need, ASSUMED (a made-up rig: round values of a
  # realistic size, as the rest of this file). None of it changes the model.
  runup: {start_rpm: 0, stop_rpm: 4000, duration_s: 2.0}
  # ASSUMED: below the first critical (about 3170 rpm, 32 % above 2400 rpm) and the
  # cross-coupled bearing's onset of instability (3724 rpm, `rotorsim stability`), which
  # lies above 1.25 x trip = 3125 rpm, the range the report's stability check covers
  operating: {min_rpm: 1000, max_rpm: 2400, trip_rpm: 2500}
  # ASSUMED: shaft seals at a quarter and three quarters of the span, 2 (0.1 mm + 1 mm per m
  # of the 40 mm shaft) = 0.28 mm diametral (a common rule of thumb for seals)
  clearances: [{x: 0.2, diametral_m: 2.8e-4}, {x: 0.6, diametral_m: 2.8e-4}]
  # ASSUMED: the disk read as a notional impeller (30 kW, its 0.25 m diameter, 12 mm exit
  # width, density ratio 1.3)
  level1:
    stages:
      - {x: 0.4, power_w: 3.0e4, diameter_m: 0.25, width_m: 0.012, density_ratio: 1.3}
