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
