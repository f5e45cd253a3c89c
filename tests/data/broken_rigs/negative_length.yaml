# Broken on purpose: a section of negative length.
name: broken rig
materials:
  steel: {E: 2.11e11, G: 8.12e10, rho: 7810.0}
shaft:
  - {length: -0.5, od: 0.05, material: steel, elements: 2}
  - {length: 1.0, od: 0.05, material: steel, elements: 4}
