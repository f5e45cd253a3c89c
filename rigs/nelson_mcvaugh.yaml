# Nelson & McVaugh (1976) overhung-disk rotor on isotropic bearings, as in the ANSYS
# Mechanical APDL Verification Manual VM247. Every value from
# ../shared/validation/nelson_mcvaugh_vm247.json (converted from cm to m); the published
# 1X critical speeds to match are in that file.
#
# Mesh: the file's 19 nodes (node_x_cm) joined by 18 elements; element k joins node k and
# node k+1 (1-based); each section below is one element of the file. Outer diameters from
# element_od_cm, inner diameters of the hollow elements 7, 8 and 18 from element_id_cm.
# The last node is at 35.56 cm (14.0 in), as the file's note_last_node recommends.
name: Nelson & McVaugh overhung-disk rotor (VM247)
description: 18 Rayleigh elements, one rigid disk at node 5, bearings at nodes 11 and 15
beam: rayleigh                      # validation file: "beam": "rayleigh" (no shear)

materials:
  # E and rho from the validation file. It gives no shear modulus, and a Rayleigh beam
  # does not use one; nu = 0.3 (ordinary steel) only satisfies the material schema.
  steel: {E: 2.078e11, nu: 0.3, rho: 7806.0}

shaft:
  - {length: 0.0127, od: 0.0102, material: steel}   # element 1: nodes 1-2, x 0..1.27 cm
  - {length: 0.0381, od: 0.0204, material: steel}   # element 2: nodes 2-3, x 1.27..5.08 cm
  - {length: 0.0254, od: 0.0152, material: steel}   # element 3: nodes 3-4, x 5.08..7.62 cm
  - {length: 0.0127, od: 0.0406, material: steel}   # element 4: nodes 4-5, x 7.62..8.89 cm
  - {length: 0.0127, od: 0.0406, material: steel}   # element 5: nodes 5-6, x 8.89..10.16 cm
  - {length: 0.0051, od: 0.0660, material: steel}   # element 6: nodes 6-7, x 10.16..10.67 cm
  - {length: 0.0076, od: 0.0660, id: 0.0304, material: steel}   # element 7 (hollow): x 10.67..11.43 cm
  - {length: 0.0127, od: 0.0508, id: 0.0356, material: steel}   # element 8 (hollow): x 11.43..12.70 cm
  - {length: 0.0076, od: 0.0508, material: steel}   # element 9: nodes 9-10, x 12.70..13.46 cm
  - {length: 0.0305, od: 0.0254, material: steel}   # element 10: nodes 10-11, x 13.46..16.51 cm
  - {length: 0.0254, od: 0.0254, material: steel}   # element 11: nodes 11-12, x 16.51..19.05 cm
  - {length: 0.0381, od: 0.0304, material: steel}   # element 12: nodes 12-13, x 19.05..22.86 cm
  - {length: 0.0381, od: 0.0304, material: steel}   # element 13: nodes 13-14, x 22.86..26.67 cm
  - {length: 0.0203, od: 0.0254, material: steel}   # element 14: nodes 14-15, x 26.67..28.70 cm
  - {length: 0.0178, od: 0.0254, material: steel}   # element 15: nodes 15-16, x 28.70..30.48 cm
  - {length: 0.0102, od: 0.0762, material: steel}   # element 16: nodes 16-17, x 30.48..31.50 cm
  - {length: 0.0304, od: 0.0406, material: steel}   # element 17: nodes 17-18, x 31.50..34.54 cm
  - {length: 0.0102, od: 0.0406, id: 0.0304, material: steel}   # element 18 (hollow): x 34.54..35.56 cm

disks:
  # validation file "disk": by mass properties, at node 5 (x = 8.89 cm)
  - {name: d1, x: 0.0889, mass: 1.401, Ip: 0.002, Id: 0.00136}

bearings:
  # validation file "bearings": isotropic, kxx = kyy = 4.378e7 N/m, undamped
  - {name: b1, x: 0.1651, kxx: 4.378e7, kyy: 4.378e7}   # node 11
  - {name: b2, x: 0.2870, kxx: 4.378e7, kyy: 4.378e7}   # node 15

analysis:
  # the six published 1X critical speeds run from 15470 to 96457 rpm
  modes: {speed_rpm: 0, count: 8}
  campbell: {start_rpm: 0, stop_rpm: 100000, points: 201}
  sweep: {start_rpm: 0, stop_rpm: 100000, points: 2001}
  # --- what `rotorsim report` and `runup` need; NOT part of the published case (VM247 gives
  # no operating range, seals or stages), so every value below is ASSUMED. None of it changes
  # the model or the validated critical speeds (tests/test_fe_validation.py).
  # The rig has no imbalance (the published case has none): add one with --set.
  runup: {start_rpm: 0, stop_rpm: 20000, duration_s: 1.0}
  # ASSUMED: between the first and second pairs of criticals: 17150 rpm is 18 % below 21000
  # rpm (16 % needed), 46600 rpm 29 % above 36000 rpm (26 % needed)
  operating: {min_rpm: 21000, max_rpm: 36000, trip_rpm: 37800}
  # ASSUMED: a seal between the disk and b1 (node 10, 25.4 mm shaft) and one outboard of b2
  # (node 16), 2 (0.1 mm + 1 mm per m of the shaft) = 0.25 mm diametral (a rule of thumb); the
  # undamped rotor's response is unbounded at 17150 rpm, passed on the way up: the report
  # fails them (judged from 0 to trip), as it must, and level I asks for level II (Q0 near 0)
  clearances: [{x: 0.1346, diametral_m: 2.5e-4}, {x: 0.3048, diametral_m: 2.5e-4}]
  # ASSUMED: the overhung disk read as a notional impeller (20 kW; 0.107 m diameter, from
  # its Ip = m D^2 / 8; 6 mm exit width, density ratio 1.5)
  level1:
    stages:
      - {x: 0.0889, power_w: 2.0e4, diameter_m: 0.107, width_m: 0.006, density_ratio: 1.5}
