# The goal spot of b1 is occupied by b2 at the start: b2 must be moved to the table first.
domain: blocks
robots:
  panda: {model: panda, base: [0.0, 0.0, 0.0]}
obstacles:
  table: {shape: box, size: [0.6, 1.0, 0.04], pose: [0.55, 0.0, -0.02]}
objects:
  b1: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.45, -0.25, 0.025]}
  b2: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.5, 0.1, 0.025]}    # on the spot
supports:
  table: {body: table}
  spot: {region: [0.47, 0.07, 0.53, 0.13], height: 0.0}   # one box fits, centre within ±5 mm
options: {margin: 0.01, steps: 10, substeps: 1}
