# A uniform solid steel shaft, simply supported at both ends, no disks, no bearings:
# the textbook case with closed-form Euler-Bernoulli and Timoshenko frequencies, used to
# check element convergence. Ideal pinned ends: lateral motion fixed, rotations free.
name: Simply supported uniform shaft
description: 1 m steel shaft, od 50 mm, 20 Timoshenko elements, pinned ends
beam: timoshenko

materials:
  steel: {E: 2.1e11, nu: 0.3, rho: 7800.0}   # generic structural steel

shaft:
  - {length: 1.0, od: 0.05, material: steel, elements: 20}

supports:                           # project extension (rotorsim): ideal constraints
  - {x: 0.0, fix: [x, y]}
  - {x: 1.0, fix: [x, y]}

analysis:
  modes: {speed_rpm: 0, count: 6}
  campbell: {start_rpm: 0, stop_rpm: 20000, points: 41}
