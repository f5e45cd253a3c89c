# A rigid rotor on two plain journal bearings: the textbook case of oil whip
# (Friswell et al. 2010, "Dynamics of Rotating Machines", section 5.5: short-bearing
# coefficients; the rotor here is rigid, so its whirl onset is the bearings' alone).
# A 20 kg disk at mid-span of a 0.4 m shaft whose material is made 100 x stiffer than
# steel and light (the shaft is a rigid link, 0.6 kg), on two identical short (Ocvirk)
# bearings, each carrying half the weight (load: static, from the rotor's statics).
# The test tests/test_bearings_whip.py checks the onset of instability against an
# independent 4-DOF rigid-rotor eigenvalue computation; `model: finite` solves the
# Reynolds equation instead (L/D = 0.3: about 10 % more stiffness than short theory).
name: Rigid rotor on plain journal bearings
description: 20 kg rigid rotor, two short plain journal bearings D 50 mm, L 15 mm, C 80 um, 20 mPa s
beam: timoshenko

materials:
  rigid: {E: 2.1e13, nu: 0.3, rho: 1000.0}   # a rigid link, not a real material

shaft:
  - {length: 0.4, od: 0.05, material: rigid, elements: 4}

disks:
  - {name: disk, x: 0.2, mass: 20.0, Ip: 0.1, Id: 0.06}

bearings:
  - name: b1
    x: 0.0
    type: plain_journal
    diameter: 0.05
    length: 0.015
    radial_clearance: 8.0e-5
    viscosity: 0.02
    model: short
    load: static
    speeds_rpm: {from: 500, to: 12000, points: 47}
  - name: b2
    x: 0.4
    type: plain_journal
    diameter: 0.05
    length: 0.015
    radial_clearance: 8.0e-5
    viscosity: 0.02
    model: short
    load: static
    speeds_rpm: {from: 500, to: 12000, points: 47}

imbalance:
  - {x: 0.2, amount: 1.0e-5, phase_deg: 0}

analysis:
  modes: {speed_rpm: 3000, count: 4}
  campbell: {start_rpm: 500, stop_rpm: 12000, points: 47}
  sweep: {start_rpm: 500, stop_rpm: 12000, points: 231}
  # from 500 rpm, where the films' damping changes steeply with speed (cyy 2e5 -> 7e4 N s/m
  # over 500..1250 rpm): the run-up takes tabulated coefficients implicitly at each step's
  # speed (tests/test_runup_speed_tables.py)
  runup: {start_rpm: 500, stop_rpm: 8000, duration_s: 5.0}
  operating: {min_rpm: 2000, max_rpm: 6000, trip_rpm: 6600}
  # ASSUMED: the journals' own running clearance, 2 C = 0.16 mm diametral (the bearings'
  # radial_clearance above), is the clearance the response is judged against
  clearances: [{x: 0.0, diametral_m: 1.6e-4}, {x: 0.4, diametral_m: 1.6e-4}]
  # ASSUMED: the disk read as a notional impeller of 0.3 m diameter (40 kW, 15 mm exit width,
  # density ratio 1.3): oil whip and aerodynamic cross-coupling on one rotor
  level1:
    stages:
      - {x: 0.2, power_w: 4.0e4, diameter_m: 0.3, width_m: 0.015, density_ratio: 1.3}
