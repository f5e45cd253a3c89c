# Broken on purpose: two actuators called ax1.
name: broken rig
materials:
  steel: {E: 2.11e11, G: 8.12e10, rho: 7810.0}
shaft:
  - {length: 0.5, od: 0.05, material: steel, elements: 2}
  - {length: 1.0, od: 0.05, material: steel, elements: 4}
disks:
  - {name: d1, x: 0.5, mass: 32.59, Ip: 0.3296, Id: 0.1781}
  - {name: d2, x: 1.0, od: 0.35, id: 0.05, width: 0.07, material: steel}
bearings:
  - {name: b1, x: 0.0, kxx: 1.0e6, kyy: 1.0e6}
  - {name: b2, x: 1.5, kxx: 1.0e6, kyy: 1.0e6}
actuators:
  - {name: ax1, type: pusher, x: 0.5, direction: x, params: {k: 1.0e6, gain: 1.0e-6}}
  - {name: ax1, type: pusher, x: 1.0, direction: y, params: {k: 1.0e6, gain: 1.0e-6}}
