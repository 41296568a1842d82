# Clutter against a wall (after Lagriffoul et al.'s TAMP benchmarks): the target t stands 1.5 cm
# from a low wall on its -y side and from boxes of its size on its other three sides, and goes
# to the bin region on the robot's left. The fingers fit in neither gap at the 1 cm margin: the
# y axis stays blocked by the wall, so both boxes on the x axis (a and b) must be moved away
# before t can be grasped, with the fingers closing along x.
domain: blocks
robots:
  panda: {model: panda, base: [0.0, 0.0, 0.0]}
obstacles:
  table: {shape: box, size: [0.7, 1.2, 0.04], pose: [0.5, 0.0, -0.02]}
  wall:  {shape: box, size: [0.06, 0.02, 0.05], pose: [0.55, -0.050, 0.025]}
objects:
  t: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.55, 0.0, 0.025]}
  a: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.615, 0.0, 0.025]}   # +x of t
  b: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.485, 0.0, 0.025]}   # -x
  c: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.55, 0.065, 0.025]}  # +y
supports:
  table: {body: table}
  bin: {region: [0.3, 0.35, 0.45, 0.5], height: 0.0}
options: {margin: 0.01, steps: 10, substeps: 1}
