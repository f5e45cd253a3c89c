# Internal (rotating) damping of the shaft material: the classic supercritical instability.
# A uniform steel shaft with a disk at mid-span on soft, damped isotropic bearings.
# The shaft's internal damping (damping.internal, rotating frame) adds a circulatory force
# that feeds the forward whirl once the spin exceeds the whirl frequency: `rotorsim
# stability` finds the loss of stability above the first critical speed, where the
# rotating damping outweighs the bearings' damping (for a Jeffcott rotor at
# w (1 + c_bearings / c_internal)).  Numbers are generic, chosen to show the effect.
# Computed by rotorsim for this file: first critical speeds 2366 / 2370 rpm (backward /
# forward); stable up to about 4700 rpm, unstable from 4750 rpm on (stability, 50 rpm
# steps); with `internal: 0` the rotor is stable over the whole range.
name: Internal damping demonstration rotor
description: 1 m steel shaft, 40 mm, 10 kg disk at mid-span, internal damping eta = 2e-4 s
beam: timoshenko

materials:
  steel: {E: 2.1e11, nu: 0.3, rho: 7800.0}

shaft:
  - {length: 1.0, od: 0.04, material: steel, elements: 10, damping: {internal: 2.0e-4}}

disks:
  - {name: disk, x: 0.5, mass: 10.0, Ip: 0.08, Id: 0.045}

bearings:
  - {name: left, x: 0.0, kxx: 2.0e6, kyy: 2.0e6, cxx: 1000.0, cyy: 1000.0}
  - {name: right, x: 1.0, kxx: 2.0e6, kyy: 2.0e6, cxx: 1000.0, cyy: 1000.0}

imbalance:
  - {x: 0.5, amount: 1.0e-4}

analysis:
  sweep: {start_rpm: 0, stop_rpm: 12000, points: 601}
  campbell: {start_rpm: 0, stop_rpm: 12000, points: 49}
  # --- what `rotorsim report` and `runup` need, ASSUMED (generic numbers, as the rest of
  # this file). None of it changes the model.
  runup: {start_rpm: 0, stop_rpm: 4000, duration_s: 2.0}    # through the first critical, below the onset
  # ASSUMED: supercritical, between the first critical (2370 rpm, 21 % below 3000 rpm) and
  # the internal-damping onset (4740 rpm), kept above 1.25 x trip = 4625 rpm, the range the
  # report's stability check covers
  operating: {min_rpm: 3000, max_rpm: 3500, trip_rpm: 3700}
  # ASSUMED: shaft seals at 0.2 and 0.8 m, 2 (0.1 mm + 1 mm per m of the 40 mm shaft) =
  # 0.28 mm diametral (a common rule of thumb for seals)
  clearances: [{x: 0.2, diametral_m: 2.8e-4}, {x: 0.8, diametral_m: 2.8e-4}]
  # ASSUMED: the 10 kg disk read as a notional impeller of 0.3 m diameter (30 kW, 15 mm exit
  # width, density ratio 1.3); the disk is given by its mass only
  level1:
    stages:
      - {x: 0.5, power_w: 3.0e4, diameter_m: 0.3, width_m: 0.015, density_ratio: 1.3}
