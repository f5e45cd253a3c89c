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
