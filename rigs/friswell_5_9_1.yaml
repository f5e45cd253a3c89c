# Friswell, Penny, Garvey & Lees, "Dynamics of Rotating Machines" (Cambridge 2010),
# Example 5.9.1: a uniform shaft with two disks on isotropic bearings at its ends.
# All values from ../shared/validation/friswell_5_9_1.json (which cites the book and the
# 6-element Timoshenko reference results); frequencies to match are in that file.
name: Friswell et al. Example 5.9.1
description: two-disk rotor on isotropic bearings, 6 Timoshenko elements
beam: timoshenko                    # validation file: "beam": "timoshenko"

materials:
  steel: {E: 211.0e9, G: 81.2e9, rho: 7810.0}   # validation file "material"

shaft:
  # validation file "shaft": length 1.5 m, od 0.05 m, solid, 6 elements; one section of 6
  # equal elements puts nodes every 0.25 m, so both disks and bearings sit on nodes.
  - {length: 1.5, od: 0.05, id: 0.0, material: steel, elements: 6}

disks:
  # validation file "disks", by geometry; the loader applies the file's
  # "disk_mass_properties_rule" (m = rho pi w (od^2-id^2)/4, Ip = m (od^2+id^2)/8,
  # Id = Ip/2 + m w^2/12) with the shaft steel.
  - {name: d1, x: 0.5, od: 0.28, id: 0.05, width: 0.07, material: steel}
  - {name: d2, x: 1.0, od: 0.35, id: 0.05, width: 0.07, material: steel}

bearings:
  # validation file "bearings": kxx = kyy = 1 MN/m, no damping, no cross-coupling
  - {name: b1, x: 0.0, kxx: 1.0e6, kyy: 1.0e6}
  - {name: b2, x: 1.5, kxx: 1.0e6, kyy: 1.0e6}

analysis:
  # the validation file gives frequencies at 0 and 4000 rpm; the first critical speeds
  # (about 86.7 rad/s = 830 rpm and 274 rad/s = 2620 rpm) lie inside these ranges
  modes: {speed_rpm: 4000, count: 6}
  campbell: {start_rpm: 0, stop_rpm: 4000, points: 81}
  sweep: {start_rpm: 0, stop_rpm: 5000, points: 1001}
  # --- what `rotorsim report` and `runup` need; NOT part of the published example (the book
  # gives no operating range, seals or stages), so every value below is ASSUMED, chosen to
  # make a plausible machine of this rotor. None of it changes the model or the validated
  # frequencies (tests/test_fe_validation.py).
  # Run-up through the first two forward criticals (830 and 2756 rpm); the rig has no
  # imbalance (the published case has none): add one, e.g. --set 'imbalance=[{x: 0.5, amount: 1e-4}]'.
  runup: {start_rpm: 0, stop_rpm: 3500, duration_s: 2.0}
  # ASSUMED: runs between the criticals: 830 rpm is 17 % below 1000 rpm (16 % needed), 2756
  # rpm 38 % above 2000 rpm (26 % needed for an undamped, unbounded AF).
  operating: {min_rpm: 1000, max_rpm: 2000, trip_rpm: 2100}
  # ASSUMED: two shaft seals between the disks and the bearings, diametral clearance
  # 2 (0.1 mm + 1 mm per m of the 50 mm shaft) = 0.3 mm (a common rule of thumb for seals).
  # The undamped rotor's response is unbounded at 830 rpm, which the machine passes on its way
  # to 1000 rpm, so the report fails these (API 617 judges them from 0 to trip), as it must.
  clearances: [{x: 0.25, diametral_m: 3.0e-4}, {x: 1.25, diametral_m: 3.0e-4}]
  # ASSUMED: disk d2 read as a notional compressor impeller (50 kW, its 0.35 m diameter, 15 mm
  # exit width, density ratio 1.3). The rotor is undamped, so any cross-coupling destabilizes
  # it (Q0 = 0): level I rightly asks for level II.
  level1:
    stages:
      - {x: 1.0, power_w: 5.0e4, diameter_m: 0.35, width_m: 0.015, density_ratio: 1.3}
