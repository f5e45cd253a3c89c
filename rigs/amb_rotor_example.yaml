# The AMB test rig ROSS ships: a flexible rotor levitated by two active magnetic bearings.
#
# Source: ROSS (github.com/petrobras/ross, the snapshot read here says version 2.3.0 and has
# ross/bearings/magnetic/), function rotor_example_amb_general_controllers() in
# ross/bearings/magnetic/amb_models.py, whose docstring cites the rig's origin: the Master's
# dissertation at the Federal University of Uberlandia, doi.org/10.14393/ufu.di.2015.186.
# The AMB element is ross/bearing_seal_element.py class MagneticBearingElement. Transcribed
# here number by number; no ROSS code is used by rotorsim. tests/test_amb_ross.py compares
# this rig's closed-loop unbalance response with ROSS's (tests/data/ross_amb_example.json,
# made by benchmarks/ross_amb_reference.py in a separate venv).
#
# Readings made in transcribing:
# - Nodes: ROSS lists 53 node positions Li and rounds them to 4 decimals before taking the
#   element lengths (0.12724 -> 0.1272, 0.15299 -> 0.153, ...); the rounded lengths are
#   written below, one section (one element) per ROSS element, so node k here is ROSS's node k.
# - Outer diameters: ROSS fills a 52-entry list by slices; `o_d1[29:40] = [19.05] * 12` puts
#   12 values in an 11-long slice, which lengthens the list by one, but the later slices
#   overwrite entries 40..51 and zip() with the 52 lengths drops the extra last entry, so the
#   elements it builds are: e0 6.35 mm, e1-e4 32, e5-e13 34.8, e14-e15 49.9, e16-e26 19.05,
#   e27-e28 54, e29-e39 19.05, e40-e41 49.9, e42-e50 34.8, e51 6.35 (all solid: i_d = 0).
# - Shaft: steel E = 1.9e11 Pa, nu = 0.30, rho = 7850; ShaftElement(shear_effects=True,
#   rotary_inertia=True, gyroscopic=True) with ROSS's default shear_method_calc="cowper"
#   (rotorsim's default shear coefficient is Cowper's too: beam: timoshenko), alpha=2.5:
#   mass-proportional damping, C_e = 2.5 M_e (beta = 0), written as damping: {alpha: 2.5}.
# - Disks (DiskElement.from_geometry: m = rho pi w (od^2 - id^2)/4, Ip = m (od^2+id^2)/8,
#   Id = Ip/2 + m w^2/12, the forms rotorsim uses for geometry disks): a central disk in three
#   slices at nodes 27, 28, 29 (od 120 mm, id 54 mm, widths 4, 7, 14 mm, steel) and the
#   bearings' rotor laminations as 16 disks at nodes 6..13 and 43..50 (od 49.8 mm, id 34.8 mm,
#   material "steel_m12" E = 2e11, nu = 0.31, rho = 7600; only rho enters a disk).
# - AMBs at nodes 12 (x = 0.153) and 43 (x = 0.5669): g0 = 1e-3 m, i0 = 1.0 A, ag = 1e-4 m^2,
#   nw = 200 turns, alpha = 0.392 rad (a rounding of pi/8, taken as given: 22.4599 deg).
#   ROSS's forms (Schweitzer & Maslen, Magnetic Bearings, Springer 2009, p. 343):
#     ki = mu0 nw^2 ag i0 cos(alpha) / g0^2   = 4.6452 N/A
#     ks = -mu0 nw^2 ag i0^2 cos(alpha) / g0^3 = -4645.2 N/m (ROSS stores it negative, as a
#       bearing stiffness; rotorsim's ks is the magnitude, force = ki i + ks x: same physics)
# - Controller: ROSS's PID C(s) = kp + ki/s + kd s / (1 + s / n_f), kp = 1000, ki = 0,
#   kd = 5, n_f = 10000 rad/s (its default), the same on both axes of each AMB, k_amp = 1,
#   k_sense = 1. ROSS turns it into synchronous coefficients
#     k_eq(W) = ks + ki k_amp k_sense Re C(iW),  c_eq(W) = ki k_amp k_sense Im C(iW) / W,
#   isotropic in x and y (its sensors_axis_rotation of 45 deg cancels for an isotropic pair).
#   Here: probes of gain 1 V/m at the AMB nodes (k_sense), amplifier 1 A/V in the AMB params
#   (k_amp, ideal as ROSS's), and per axis a diagram pid block, kp 1000, ki 0, kd 5 s,
#   derivative_filter_hz = n_f / (2 pi) = 1591.549... Hz. At the running speed the closed
#   loop is exactly ROSS's k_eq, c_eq.
# - What that controller does: kp k_sense k_amp ki = 1000 ki equals ks exactly (ks / ki =
#   i0 / g0 = 1000 A/m), so the bearings have NO static stiffness: k_eq(W) = ki kd W^2 / n_f
#   / (1 + (W / n_f)^2) (25.5 N/m at 1000 rpm), c_eq ~ ki kd = 23.2 N s/m. The closed loop's
#   rigid-body poles sit at s = 0 (rotorsim finds them within 2e-5 1/s of it, of either
#   sign by round-off; `rotorsim stability` reports the least damped mode at 0 Hz, zeta 0,
#   and the range stable), the rotor cannot carry its weight (rotorsim check: 6.9 A of control
#   current on y at i0 = 1 A), and the bending mode near 6340 rpm is lightly damped (AF ~140,
#   an orbit above the gap for this imbalance). ROSS's example is a model for synchronous
#   response and time-response checks, not a design to copy; it is transcribed as given.
# - ROSS fits the AMB coefficients it samples with a smoothing spline (UnivariateSpline in
#   BearingElement._process_coefficient), which does not pass through the samples: the
#   reference is made with the samples themselves (benchmarks/ross_amb_reference.py); with
#   ROSS's spline its response differs by up to 9e-5 of the largest amplitude (at 1000 rpm).
# - Imbalance: ROSS's AMB tests put m_u e = 0.010 kg x 0.002 m at node 27 (the central disk);
#   the same 2e-5 kg m here.
name: ROSS AMB rotor example (UFU 2015)
description: >
  Flexible test rotor (0.6461 m, 52 Timoshenko elements, a central disk and rotor
  laminations) levitated by two active magnetic bearings under per-axis PID control:
  ROSS's rotor_example_amb_general_controllers, from doi.org/10.14393/ufu.di.2015.186.
beam: timoshenko

materials:
  steel: {E: 1.9e11, nu: 0.30, rho: 7850.0}
  steel_m12: {E: 2.0e11, nu: 0.31, rho: 7600.0}

shaft:                   # one section per ROSS element; ROSS node k = the k-th node here
  - {length: 0.012, od: 0.00635, material: steel, damping: {alpha: 2.5}}     # e0: nodes 0-1, x = 0.0..0.012
  - {length: 0.02, od: 0.032, material: steel, damping: {alpha: 2.5}}     # e1: nodes 1-2, x = 0.012..0.032
  - {length: 0.02, od: 0.032, material: steel, damping: {alpha: 2.5}}     # e2: nodes 2-3, x = 0.032..0.052
  - {length: 0.02, od: 0.032, material: steel, damping: {alpha: 2.5}}     # e3: nodes 3-4, x = 0.052..0.072
  - {length: 0.02, od: 0.032, material: steel, damping: {alpha: 2.5}}     # e4: nodes 4-5, x = 0.072..0.092
  - {length: 0.02, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e5: nodes 5-6, x = 0.092..0.112
  - {length: 0.0088, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e6: nodes 6-7, x = 0.112..0.1208
  - {length: 0.0064, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e7: nodes 7-8, x = 0.1208..0.1272
  - {length: 0.0076, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e8: nodes 8-9, x = 0.1272..0.1348
  - {length: 0.0057, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e9: nodes 9-10, x = 0.1348..0.1405
  - {length: 0.0064, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e10: nodes 10-11, x = 0.1405..0.1469
  - {length: 0.0061, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e11: nodes 11-12, x = 0.1469..0.153
  - {length: 0.0062, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e12: nodes 12-13, x = 0.153..0.1592
  - {length: 0.0061, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e13: nodes 13-14, x = 0.1592..0.1653
  - {length: 0.0151, od: 0.0499, material: steel, damping: {alpha: 2.5}}     # e14: nodes 14-15, x = 0.1653..0.1804
  - {length: 0.0101, od: 0.0499, material: steel, damping: {alpha: 2.5}}     # e15: nodes 15-16, x = 0.1804..0.1905
  - {length: 0.0158, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e16: nodes 16-17, x = 0.1905..0.2063
  - {length: 0.0158, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e17: nodes 17-18, x = 0.2063..0.2221
  - {length: 0.0158, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e18: nodes 18-19, x = 0.2221..0.2379
  - {length: 0.0158, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e19: nodes 19-20, x = 0.2379..0.2537
  - {length: 0.0158, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e20: nodes 20-21, x = 0.2537..0.2695
  - {length: 0.0158, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e21: nodes 21-22, x = 0.2695..0.2853
  - {length: 0.0158, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e22: nodes 22-23, x = 0.2853..0.3011
  - {length: 0.0158, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e23: nodes 23-24, x = 0.3011..0.3169
  - {length: 0.0074, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e24: nodes 24-25, x = 0.3169..0.3243
  - {length: 0.012, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e25: nodes 25-26, x = 0.3243..0.3363
  - {length: 0.0217, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e26: nodes 26-27, x = 0.3363..0.358
  - {length: 0.006, od: 0.054, material: steel, damping: {alpha: 2.5}}     # e27: nodes 27-28, x = 0.358..0.364
  - {length: 0.0065, od: 0.054, material: steel, damping: {alpha: 2.5}}     # e28: nodes 28-29, x = 0.364..0.3705
  - {length: 0.012, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e29: nodes 29-30, x = 0.3705..0.3825
  - {length: 0.0161, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e30: nodes 30-31, x = 0.3825..0.3986
  - {length: 0.0161, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e31: nodes 31-32, x = 0.3986..0.4147
  - {length: 0.0161, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e32: nodes 32-33, x = 0.4147..0.4308
  - {length: 0.0161, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e33: nodes 33-34, x = 0.4308..0.4469
  - {length: 0.0161, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e34: nodes 34-35, x = 0.4469..0.463
  - {length: 0.0161, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e35: nodes 35-36, x = 0.463..0.4791
  - {length: 0.0161, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e36: nodes 36-37, x = 0.4791..0.4952
  - {length: 0.0161, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e37: nodes 37-38, x = 0.4952..0.5113
  - {length: 0.0161, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e38: nodes 38-39, x = 0.5113..0.5274
  - {length: 0.0082, od: 0.01905, material: steel, damping: {alpha: 2.5}}     # e39: nodes 39-40, x = 0.5274..0.5356
  - {length: 0.0101, od: 0.0499, material: steel, damping: {alpha: 2.5}}     # e40: nodes 40-41, x = 0.5356..0.5457
  - {length: 0.015, od: 0.0499, material: steel, damping: {alpha: 2.5}}     # e41: nodes 41-42, x = 0.5457..0.5607
  - {length: 0.0062, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e42: nodes 42-43, x = 0.5607..0.5669
  - {length: 0.0062, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e43: nodes 43-44, x = 0.5669..0.5731
  - {length: 0.0061, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e44: nodes 44-45, x = 0.5731..0.5792
  - {length: 0.0064, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e45: nodes 45-46, x = 0.5792..0.5856
  - {length: 0.0057, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e46: nodes 46-47, x = 0.5856..0.5913
  - {length: 0.0076, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e47: nodes 47-48, x = 0.5913..0.5989
  - {length: 0.0064, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e48: nodes 48-49, x = 0.5989..0.6053
  - {length: 0.0088, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e49: nodes 49-50, x = 0.6053..0.6141
  - {length: 0.02, od: 0.0348, material: steel, damping: {alpha: 2.5}}     # e50: nodes 50-51, x = 0.6141..0.6341
  - {length: 0.012, od: 0.00635, material: steel, damping: {alpha: 2.5}}     # e51: nodes 51-52, x = 0.6341..0.6461

disks:
  - {name: disk_n27, x: 0.358, od: 0.12, id: 0.054, width: 0.004, material: steel}
  - {name: disk_n28, x: 0.364, od: 0.12, id: 0.054, width: 0.007, material: steel}
  - {name: disk_n29, x: 0.3705, od: 0.12, id: 0.054, width: 0.014, material: steel}
  - {name: lam_n6, x: 0.112, od: 0.0498, id: 0.0348, width: 0.0088, material: steel_m12}
  - {name: lam_n7, x: 0.1208, od: 0.0498, id: 0.0348, width: 0.0064, material: steel_m12}
  - {name: lam_n8, x: 0.1272, od: 0.0498, id: 0.0348, width: 0.0075, material: steel_m12}
  - {name: lam_n9, x: 0.1348, od: 0.0498, id: 0.0348, width: 0.0057, material: steel_m12}
  - {name: lam_n10, x: 0.1405, od: 0.0498, id: 0.0348, width: 0.0064, material: steel_m12}
  - {name: lam_n11, x: 0.1469, od: 0.0498, id: 0.0348, width: 0.0061, material: steel_m12}
  - {name: lam_n12, x: 0.153, od: 0.0498, id: 0.0348, width: 0.0062, material: steel_m12}
  - {name: lam_n13, x: 0.1592, od: 0.0498, id: 0.0348, width: 0.0062, material: steel_m12}
  - {name: lam_n43, x: 0.5669, od: 0.0498, id: 0.0348, width: 0.0062, material: steel_m12}
  - {name: lam_n44, x: 0.5731, od: 0.0498, id: 0.0348, width: 0.0062, material: steel_m12}
  - {name: lam_n45, x: 0.5792, od: 0.0498, id: 0.0348, width: 0.0061, material: steel_m12}
  - {name: lam_n46, x: 0.5856, od: 0.0498, id: 0.0348, width: 0.0064, material: steel_m12}
  - {name: lam_n47, x: 0.5913, od: 0.0498, id: 0.0348, width: 0.0057, material: steel_m12}
  - {name: lam_n48, x: 0.5989, od: 0.0498, id: 0.0348, width: 0.0075, material: steel_m12}
  - {name: lam_n49, x: 0.6053, od: 0.0498, id: 0.0348, width: 0.0064, material: steel_m12}
  - {name: lam_n50, x: 0.6141, od: 0.0498, id: 0.0348, width: 0.0088, material: steel_m12}

bearings: []             # levitated by the AMBs alone

imbalance:
  - {x: 0.358, amount: 2.0e-5, phase_deg: 0}     # node 27: 10 g x 2 mm, as ROSS's AMB tests

sensors:                 # collocated probes, k_sense = 1 V/m
  - {name: p1x, x: 0.153, direction: x, gain: 1.0}
  - {name: p1y, x: 0.153, direction: y, gain: 1.0}
  - {name: p2x, x: 0.5669, direction: x, gain: 1.0}
  - {name: p2y, x: 0.5669, direction: y, gain: 1.0}

actuators:
  - &amb
    name: m1x
    type: magnetic_bearing
    x: 0.153             # ROSS node 12
    direction: x
    params:
      gap: 1.0e-3
      bias_current: 1.0
      pole_area: 1.0e-4
      turns: 200
      pole_angle_deg: 22.459945569128273      # 0.392 rad
      amplifier: {gain: 1.0}                   # k_amp = 1 A/V, ideal
  - {<<: *amb, name: m1y, direction: y}
  - {<<: *amb, name: m2x, x: 0.5669}          # ROSS node 43
  - {<<: *amb, name: m2y, x: 0.5669, direction: y}

controller:              # ROSS's PID per axis: kp + ki/s + kd s / (1 + s / n_f)
  type: diagram
  blocks:
    - &pid {name: c1x, type: pid, kp: 1000.0, ki: 0.0, kd: 5.0, derivative_filter_hz: 1591.5494309189535}
    - {<<: *pid, name: c1y}
    - {<<: *pid, name: c2x}
    - {<<: *pid, name: c2y}
  connections:
    - {from: p1x, to: c1x}
    - {from: c1x, to: m1x}
    - {from: p1y, to: c1y}
    - {from: c1y, to: m1y}
    - {from: p2x, to: c2x}
    - {from: c2x, to: m2x}
    - {from: p2y, to: c2y}
    - {from: c2y, to: m2y}

analysis:
  sweep: {start_rpm: 0, stop_rpm: 30000, points: 601}
  # --- what `rotorsim report` and `runup` need, ASSUMED (ROSS's example gives no operating
  # data). None of it changes the model.
  runup: {start_rpm: 0, stop_rpm: 12000, duration_s: 2.0}
  # ASSUMED: above the lightly damped bending mode near 6340 rpm (about 20 % below the range)
  operating: {min_rpm: 8000, max_rpm: 12000, trip_rpm: 13000}
  # ASSUMED: backup (catcher) bearings at the AMBs with half the 1 mm magnetic gap as radial
  # clearance (1 mm diametral)
  clearances: [{x: 0.153, diametral_m: 1.0e-3}, {x: 0.5669, diametral_m: 1.0e-3}]
  # ASSUMED: the central disk read as a notional impeller (5 kW, its 0.12 m diameter, 5 mm exit
  # width, density ratio 1.2)
  level1:
    stages:
      - {x: 0.3645, power_w: 5.0e3, diameter_m: 0.12, width_m: 0.005, density_ratio: 1.2}
