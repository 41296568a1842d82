# Five 5 cm boxes spread on the table are stacked bottom-up on a target spot into a 25 cm tower.
domain: blocks
robots:
  panda: {model: panda, base: [0.0, 0.0, 0.0]}
obstacles:
  table: {shape: box, size: [0.6, 1.0, 0.04], pose: [0.55, 0.0, -0.02]}
objects:                                        # 0.36-0.63 m from the base
  b1: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.45, -0.25, 0.025]}
  b2: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.6, -0.1, 0.025]}
  b3: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.4, 0.3, 0.025]}
  b4: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.6, 0.1, 0.025]}
  b5: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.55, 0.3, 0.025]}
supports:
  table: {body: table}
  spot: {region: [0.47, 0.07, 0.53, 0.13], height: 0.0}   # one box fits, centre within ±5 mm
options: {margin: 0.01, steps: 15, substeps: 1}   # with 10 steps a held box cut 1.6 mm into the tower between points
