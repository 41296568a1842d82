# b1 stands under a low ceiling (a 2 cm slab, underside 0.36 m above the table): the Panda can
# pick a single box there with a top grasp (needs >= 0.33 m, measured) but not stack three boxes
# (needs >= 0.43 m, measured), so the tower must be built elsewhere, e.g. on the open region.
domain: blocks
robots:
  panda: {model: panda, base: [0.0, 0.0, 0.0]}
obstacles:
  table: {shape: box, size: [0.6, 1.0, 0.04], pose: [0.55, 0.0, -0.02]}
  ceiling: {shape: box, size: [0.35, 0.35, 0.02], pose: [0.675, -0.325, 0.37]}   # x 0.50-0.85, y -0.50 to -0.15
objects:
  b1: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.55, -0.2, 0.025]}          # under the ceiling
  b2: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.45, 0.2, 0.025]}
  b3: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.55, 0.3, 0.025]}
supports:
  table: {body: table}
  open: {region: [0.46, 0.06, 0.54, 0.14], height: 0.0}   # no ceiling above
options: {margin: 0.01, steps: 10, substeps: 1}
