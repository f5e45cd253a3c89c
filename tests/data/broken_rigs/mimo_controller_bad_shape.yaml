# Broken on purpose: a two-input two-output state-space controller whose B has one column.
name: broken rig
materials:
  steel: {E: 2.11e11, G: 8.12e10, rho: 7810.0}
shaft:
  - {length: 1.5, od: 0.05, material: steel, elements: 6}
bearings:
  - {name: b1, x: 0.0, kxx: 1.0e6, kyy: 1.0e6}
  - {name: b2, x: 1.5, kxx: 1.0e6, kyy: 1.0e6}
sensors:
  - {name: px, x: 0.5, direction: x, gain: 7874.0}
  - {name: py, x: 0.5, direction: y, gain: 7874.0}
actuators:
  - {name: ax, type: pusher, x: 0.25, direction: x, params: {k: 5.0e6, gain: 1.0e-6}}
  - {name: ay, type: pusher, x: 0.25, direction: y, params: {k: 5.0e6, gain: 1.0e-6}}
controller:
  type: state_space
  inputs: [px, py]
  outputs: [ax, ay]
  A: [[-1000.0, 0.0], [0.0, -1000.0]]
  B: [[1.0], [1.0]]
  C: [[1.0, 0.0], [0.0, 1.0]]
