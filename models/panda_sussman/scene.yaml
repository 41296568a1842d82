# Sussman anomaly with 5 cm cubes in front of a Panda.
domain: blocks
robots:
  panda: {model: panda}
obstacles:
  table: {shape: box, size: [0.6, 1.0, 0.04], pose: [0.5, 0.0, -0.02]}
objects:
  a: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.45, -0.15, 0.025]}
  c: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.45, -0.15, 0.075]}
  b: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.5, 0.15, 0.025]}
supports:
  table: {body: table}
