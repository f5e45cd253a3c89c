# Broken on purpose: a badly indented key.
name: broken rig
materials:
  steel: {E: 2.11e11, G: 8.12e10, rho: 7810.0}
shaft:
  - {length: 1.5, od: 0.05, material: steel}
    elements: 6
