# The Franka Panda moves a 5 cm box 40 cm across the table into a goal region.
domain: blocks
robots:
  panda:
    model: panda            # example-robot-data; start: the SRDF's default pose
    base: [0.0, 0.0, 0.0]
obstacles:
  table: {shape: box, size: [0.6, 1.0, 0.04], pose: [0.55, 0.0, -0.02]}
objects:
  b1: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.5, -0.2, 0.025]}
supports:
  table: {body: table}
  goal: {region: [0.45, 0.15, 0.55, 0.25], height: 0.0}
options: {margin: 0.01, steps: 10, substeps: 1}
