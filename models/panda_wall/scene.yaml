# A 25 cm wall stands between the box and its goal region: the box must be lifted over it.
domain: blocks
robots:
  panda: {model: panda, base: [0.0, 0.0, 0.0]}
obstacles:
  table: {shape: box, size: [0.6, 1.0, 0.04], pose: [0.55, 0.0, -0.02]}
  wall: {shape: box, size: [0.3, 0.02, 0.25], pose: [0.5, 0.0, 0.125]}
objects:
  b1: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.5, -0.2, 0.025]}
supports:
  table: {body: table}
  goal: {region: [0.45, 0.15, 0.55, 0.25], height: 0.0}
options: {margin: 0.01, steps: 10, substeps: 1}
