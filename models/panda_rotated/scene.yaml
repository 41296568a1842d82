# Two boxes standing turned on the table (yaw 0.6 and -0.9 rad) go into one goal region.
domain: blocks
robots:
  panda: {model: panda}
obstacles:
  table: {shape: box, size: [0.8, 1.2, 0.04], pose: [0.5, 0.0, -0.02]}
objects:
  b1: {shape: box, size: [0.06, 0.04, 0.05], pose: [0.45, -0.25, 0.025, 0.0, 0.0, 0.2955, 0.9553]}
  b2: {shape: box, size: [0.05, 0.05, 0.08], pose: [0.6, -0.1, 0.04, 0.0, 0.0, -0.4350, 0.9004]}
supports:
  table: {body: table}
  goal: {region: [0.4, 0.15, 0.6, 0.3], height: 0.0}
