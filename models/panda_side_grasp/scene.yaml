# The Franka Panda picks a 4 x 4 x 7 cm box from the side and stands it in a goal region
# 40 cm away. At the box's centre height (3.5 cm) the hand would come within the margin of the
# table; the side grasp's free height (refinement.yaml of blocks_side: `grasps`) lets it hold
# the box higher.
domain: blocks_side
robots:
  panda: {model: panda, base: [0.0, 0.0, 0.0]}
obstacles:
  table: {shape: box, size: [0.6, 1.0, 0.04], pose: [0.55, 0.0, -0.02]}
objects:
  b1: {shape: box, size: [0.04, 0.04, 0.07], pose: [0.45, -0.2, 0.035]}
supports:
  table: {body: table}
  goal: {region: [0.45, 0.15, 0.55, 0.25], height: 0.0}
options: {margin: 0.01, steps: 10, substeps: 1}
