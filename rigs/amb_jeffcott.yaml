# A Jeffcott rotor on two active magnetic bearings: closed forms for checking by hand.
#
# A 0.4 m steel shaft (40 mm) with a central disk, levitated by AMBs alone (bearings: []):
# one magnetic_bearing axis in x and y at each end (a = 0.2 m from the centre), each read by
# a collocated probe and closed by its own PD loop. docs/actuators.md has the AMB model.
#
# AMB (Schweitzer & Maslen, Magnetic Bearings, Springer 2009; the forms of ROSS's
# MagneticBearingElement), differential pair at its bias:
#   ki = mu0 n^2 A i0 cos(alpha) / g0^2   = 27.86 N/A
#   ks = mu0 n^2 A i0^2 cos(alpha) / g0^3 = 1.1145e5 N/m  (negative stiffness: F = ki i + ks x)
#   linear load capacity ki min(i_max - i0, i0) = 55.73 N (i_max = 4 A = 2 i0)
# Under PD (command = -kp g_s x - kd g_s x', amplifier 1 A/V, probes g_s = 1e4 V/m):
#   k_eq = ki g_s kp - ks = 4.458e5 N/m       c_eq = ki g_s kd = 835.9 N s/m
# Rigid rotor (m = 7.792 kg: shaft 3.936, disk 3.856; Id = 0.05897 kg m^2 about the centre,
# Ip = 0.01240 kg m^2), at 0 rpm:
#   translation  m s^2 + 2 c_eq s + 2 k_eq = 0:            53.84 Hz undamped, zeta 0.3171,
#                                                           damped 51.06 Hz
#   tilt         Id s^2 + 2 a^2 c_eq s + 2 a^2 k_eq = 0:   123.8 Hz undamped, zeta 0.7291,
#                                                           damped 84.71 Hz
# rotorsim closed-loop-campbell (the flexible shaft, 48 EI / L^3 = 1.95e7 N/m in series
# with 2 k_eq = 8.9e5 N/m): 50.80 Hz zeta 0.3046 and 85.09 Hz zeta 0.7278; the first
# bending pair at 846 Hz (zeta 0.146).
# AVC off (zero command): m s^2 = 2 ks, so real poles at +sqrt(2 ks / m) = +169.1 1/s
# (translation) and +a sqrt(2 ks / Id) = +388.9 1/s (tilt); the model: +169.8 and +389.1
# (shaft flexibility). `rotorsim stability --avc off` reports it unstable at every speed.
# At rest each y axis carries half the weight, m g / 2 = 38.20 N: with integral action a
# static control current of 38.20 / ki = 1.371 A and a load margin of 17.52 N
# (`rotorsim check`). This PD has no integral term: it carries the weight with an offset
# of 38.20 / k_eq = 86 um (17 % of the 500 um gap).
name: AMB Jeffcott rotor
description: >
  A central disk on a steel shaft levitated by two active magnetic bearings (x and y at
  each end), collocated probes, PD control per axis.
beam: timoshenko

materials:
  steel: {E: 2.07e11, nu: 0.29, rho: 7830.0}

shaft:
  - {length: 0.40, od: 0.04, material: steel, elements: 8}

disks:
  - {name: disk, x: 0.20, od: 0.15, id: 0.04, width: 0.03, material: steel}

bearings: []

imbalance:
  - {x: 0.20, amount: 1.0e-5, phase_deg: 0}        # 10 g mm at the disk

sensors:
  - {name: p1x, x: 0.0, direction: x, gain: 1.0e4}
  - {name: p1y, x: 0.0, direction: y, gain: 1.0e4}
  - {name: p2x, x: 0.4, direction: x, gain: 1.0e4}
  - {name: p2y, x: 0.4, direction: y, gain: 1.0e4}

actuators:
  - &amb
    name: m1x
    type: magnetic_bearing
    x: 0.0
    direction: x
    params: &geometry
      gap: 5.0e-4
      bias_current: 2.0
      pole_area: 3.0e-4
      turns: 100
      pole_angle_deg: 22.5
      amplifier: {gain: 1.0}
      current_limit_a: 4.0
  - {<<: *amb, name: m1y, direction: y}
  - {<<: *amb, name: m2x, x: 0.4}
  - {<<: *amb, name: m2y, x: 0.4, direction: y}

controller:
  type: pd
  kp: 2.0
  kd: 0.003
  loops:
    - {sensor: p1x, actuator: m1x}
    - {sensor: p1y, actuator: m1y}
    - {sensor: p2x, actuator: m2x}
    - {sensor: p2y, actuator: m2y}

analysis:
  sweep: {start_rpm: 0, stop_rpm: 30000, points: 601}
  # --- what `rotorsim report` and `runup` need, ASSUMED (a made-up rig). None of it changes
  # the model.
  runup: {start_rpm: 0, stop_rpm: 30000, duration_s: 2.0}
  # ASSUMED: above the heavily damped rigid-body modes (51 and 85 Hz, 3050 and 5100 rpm, AF
  # below 2.5: no margin needed) and far below the first bending pair (846 Hz, 50800 rpm).
  # With the controller failed the AMBs cannot levitate the rotor: the report fails that
  # loop state, as it should.
  operating: {min_rpm: 8000, max_rpm: 20000, trip_rpm: 22000}
  # ASSUMED: backup (catcher) bearings at the AMBs with half the 0.5 mm magnetic gap as radial
  # clearance (0.5 mm diametral), the usual choice so the rotor never touches the poles
  clearances: [{x: 0.0, diametral_m: 5.0e-4}, {x: 0.4, diametral_m: 5.0e-4}]
  # ASSUMED: the disk read as a notional impeller (15 kW, its 0.15 m diameter, 8 mm exit width,
  # density ratio 1.3)
  level1:
    stages:
      - {x: 0.2, power_w: 1.5e4, diameter_m: 0.15, width_m: 0.008, density_ratio: 1.3}
