# Clutter (after Lagriffoul et al.'s TAMP benchmarks): the target t stands among four boxes of
# its size, 1.5 cm from it on every side, and goes to the goal region. The Panda's fingers do
# not fit in a 1.5 cm gap with the 1 cm margin: before t can be grasped, both neighbours on one
# axis must be moved away, and t grasped with the fingers closing along that axis.
domain: blocks
robots:
  panda: {model: panda, base: [0.0, 0.0, 0.0]}
obstacles:
  table: {shape: box, size: [0.6, 1.0, 0.04], pose: [0.55, 0.0, -0.02]}
objects:
  t:  {shape: box, size: [0.05, 0.05, 0.05], pose: [0.5, 0.0, 0.025]}
  n1: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.565, 0.0, 0.025]}    # +x of t
  n2: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.435, 0.0, 0.025]}    # -x
  n3: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.5, 0.065, 0.025]}    # +y
  n4: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.5, -0.065, 0.025]}   # -y
supports:
  table: {body: table}
  goal: {region: [0.4, 0.3, 0.5, 0.4], height: 0.0}
options: {margin: 0.01, steps: 10, substeps: 1}
