# A standing cylinder (4 cm across, 8 cm tall) picked from the side (blocks_side: at any angle
# about its axis, at a height within ±80 % of its half height) and stood in a goal region.
domain: blocks_side
robots:
  panda: {model: panda, base: [0.0, 0.0, 0.0]}
obstacles:
  table: {shape: box, size: [0.6, 1.0, 0.04], pose: [0.55, 0.0, -0.02]}
objects:
  c1: {shape: cylinder, size: [0.02, 0.08], pose: [0.5, -0.2, 0.04]}
supports:
  table: {body: table}
  goal: {region: [0.45, 0.15, 0.55, 0.25], height: 0.0}
options: {margin: 0.01, steps: 10, substeps: 1}
