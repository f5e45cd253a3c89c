# Broken on purpose: a negative internal damping coefficient on a shaft section.
name: broken rig
materials:
  steel: {E: 2.11e11, G: 8.12e10, rho: 7810.0}
shaft:
  - {length: 0.5, od: 0.05, material: steel, elements: 2, damping: {beta: 1.0e-5, internal: -2.0e-4}}
  - {length: 1.0, od: 0.05, material: steel, elements: 4}
bearings:
  - {name: b1, x: 0.0, kxx: 1.0e6, kyy: 1.0e6}
  - {name: b2, x: 1.5, kxx: 1.0e6, kyy: 1.0e6}
