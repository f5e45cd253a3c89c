# A documented SURROGATE of the NASA Lewis AVC rig of the seed paper's Fig. 16
# (Tang, Palazzolo, Kascak, Montague 1997; ../shared/notes/model-notes.md section 4).
#
# What is known: an air-turbine-driven overhung-disk rotor ("FULL DISK, OD." in the caption,
# read as overhung disk), a PD controller with G_K = 5.06 and G_c = -40.0, four
# piezohydraulic actuators, and a run across a critical speed. No public source gives the
# shaft, bearing, housing or controller numbers, so every number below that is not one of
# the paper's actuator parameters is ASSUMED, and marked so with the reason. The
# reproduction is judged on what the figure shows: a critical-speed peak, much reduced with
# AVC on, and a stable loop; not on absolute amplitudes.
#
# Reading of the controller gains (ASSUMED):
# - G_K = 5.06 is the proportional gain in volts of controller output per volt of probe
#   signal: kp = 5.06.
# - G_c = -40.0 is read as the derivative gain in V per (V/ms), i.e. kd = 40e-3 s, with
#   the minus sign taken as the paper's sign convention (its loop adds the derivative
#   term with the opposite sign to ours); rotorsim's loop is command = -gain * C(s) * probe
#   (rig-format.md), so a positive kd is the damping the paper's controller provides.
#   (With kd = 0.004 s, the value in rig-format.md's example, the derivative term is too
#   weak to matter against the actuators' own passive damping.)
# - A power amplifier between controller and piezo stack is not in the paper's model; the
#   loops' gain of 10 V/V stands for it (ASSUMED: typical of piezo drive amplifiers). The
#   opposite actuator of each push-pull pair gets gain -10 (it pushes along -x or -y).
#
# What the model shows (rotorsim reproduce fig16 prints the numbers): the actuators'
# hydraulic block, as curve-fitted by the paper (Eqs. 66-67, stable reading), feeds power
# into the housing between about 159 and 1628 Hz, so with zero command the housing mode
# near 11,000 rpm (about 190 Hz) is lightly damped and dominates the response; the PD loop
# damps it.
name: NASA Lewis AVC rig (surrogate)
description: >
  Overhung-disk rotor; the bearing next to the disk sits in a flexible housing pushed by
  four piezohydraulic actuators (x, -x, y, -y) under collocated PD control.
beam: timoshenko

materials:
  steel: {E: 2.07e11, nu: 0.29, rho: 7830.0}        # ASSUMED: generic steel

shaft:                                               # ASSUMED: 25 mm shaft, 0.4 m span,
  - {length: 0.40, od: 0.025, material: steel, elements: 16}   # 0.1 m overhang
  - {length: 0.10, od: 0.025, material: steel, elements: 4}

disks:                                               # ASSUMED: a full (solid-web) steel disk
  - {name: disk, x: 0.48, od: 0.20, id: 0.025, width: 0.025, material: steel}

bearings:
  # ASSUMED: ball bearings (2e7 N/m); b1 at the turbine end on rigid supports
  - {name: b1, x: 0.0, kxx: 2.0e7, kyy: 2.0e7, cxx: 200.0, cyy: 200.0}
  # b2 next to the disk in a flexible housing (ASSUMED mass, support stiffness and damping:
  # the damping of 1500 N s/m keeps the housing stable against the hydraulic block's
  # active band with zero command)
  - name: b2
    x: 0.40
    kxx: 2.0e7
    kyy: 2.0e7
    housing: {mass: 10.0, kxx: 1.0e6, kyy: 1.0e6, cxx: 1500.0, cyy: 1500.0}

imbalance:
  - {x: 0.48, amount: 5.0e-5, phase_deg: 0}          # ASSUMED: 5 g cm at the disk

sensors:
  # 200 mV/mil proximity probes (7874 V/m), the Bently probes the paper used elsewhere;
  # px/py are collocated with the actuators, disk_x only monitors
  - {name: px, on: housing:b2, direction: x, gain: 7874.0}
  - {name: py, on: housing:b2, direction: y, gain: 7874.0}
  - {name: disk_x, x: 0.48, direction: x, gain: 7874.0}
  - {name: disk_y, x: 0.48, direction: y, gain: 7874.0}

actuators:
  # the paper's parameters (Eqs. 52-53 text; hydraulic block Eqs. 66-67 in the stable
  # reading of model-notes.md section 2.2)
  - &piezohydraulic
    name: ax1
    type: piezohydraulic
    on: housing:b2
    direction: x
    params:
      piezo: {Ke: 33.0e6, KH: 15.0e6, m: 0.09, me: 0.023, CH: 500.0, d33n: 9.0e-7}
      hydraulic:
        G21_inv: {num: [1.36e6, 8.726], den: [1.0, 1.285e-4, 1.2638e-8]}
        G22:     {num: [-0.42, -1.189e-3], den: [1.0, 1.041e-3, 4.86e-7]}
  - {<<: *piezohydraulic, name: ax2, direction: -x}
  - {<<: *piezohydraulic, name: ay1, direction: y}
  - {<<: *piezohydraulic, name: ay2, direction: -y}

controller:
  type: pd
  kp: 5.06                      # G_K (see the reading above)
  kd: 0.040                     # |G_c| = 40 read in V/(V/ms) (ASSUMED units)
  derivative_filter_hz: 2000    # ASSUMED: the rig-format example's filter
  loops:
    - {sensor: px, actuator: ax1, gain: 10.0}       # gain = ASSUMED amplifier, 10 V/V
    - {sensor: px, actuator: ax2, gain: -10.0}
    - {sensor: py, actuator: ay1, gain: 10.0}
    - {sensor: py, actuator: ay2, gain: -10.0}

analysis:
  sweep: {start_rpm: 0, stop_rpm: 12000, points: 601}
  runup: {start_rpm: 0, stop_rpm: 12000, duration_s: 10.0}
  # --- what `rotorsim report` needs. The paper gives no operating range, seals or stages:
  # ASSUMED, like the rest of this surrogate. None of it changes the model (fig16).
  # ASSUMED: 3000..9000 rpm, trip 9900 (the range tests/test_report.py used before), above the
  # first critical (about 2090 rpm). The report finds the housing mode's damped critical at
  # 11875 rpm with the loop closed (AF 2.7, 32 % above 9000 rpm: passes) and at 11254 rpm with
  # the controller failed (25 %: fails its margin), so the AVC is what makes this range work
  operating: {min_rpm: 3000, max_rpm: 9000, trip_rpm: 9900}
  # ASSUMED: seals at mid-span and between b2 and the disk, 2 (0.1 mm + 1 mm per m of the
  # 25 mm shaft) = 0.25 mm diametral (a common rule of thumb for seals)
  clearances: [{x: 0.2, diametral_m: 2.5e-4}, {x: 0.45, diametral_m: 2.5e-4}]
  # ASSUMED: the overhung disk read as a notional stage (10 kW, its 0.2 m diameter, 10 mm exit
  # width, density ratio 1.2); the real rig's air turbine is not a compressor stage
  level1:
    stages:
      - {x: 0.48, power_w: 1.0e4, diameter_m: 0.2, width_m: 0.01, density_ratio: 1.2}
