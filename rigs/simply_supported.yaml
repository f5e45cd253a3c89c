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
  # --- what `rotorsim report`, `sweep` and `runup` need; ASSUMED (the textbook case has no
  # operating range or seals). None of it changes the model. The shaft has no imbalance: add
  # one with --set 'imbalance=[{x: 0.5, amount: 1e-4}]'.
  sweep: {start_rpm: 0, stop_rpm: 8000, points: 401}
  runup: {start_rpm: 0, stop_rpm: 8000, duration_s: 2.0}
  # ASSUMED: subcritical, the first critical (6085 rpm) 52 % above 4000 rpm
  operating: {min_rpm: 1500, max_rpm: 4000, trip_rpm: 4400}
  # ASSUMED: a seal at a quarter span, 2 (0.1 mm + 1 mm per m of the 50 mm shaft) = 0.3 mm
  # diametral (a rule of thumb). No level I stages: a bare shaft has no impeller to place
  # one at (the report lists level I, and the critical speed map without bearings, as not assessed).
  clearances: [{x: 0.25, diametral_m: 3.0e-4}]
