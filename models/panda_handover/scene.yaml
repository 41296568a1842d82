# Two Pandas 1.2 m apart along y, each with its own table. The 20 cm tall box starts on a's
# table, out of b's reach; the goal region is on b's table, out of a's reach (a Panda reaches
# about 0.85 m): a picks it from the top, hands it to b, who grasps it from the side.
domain: handover
robots:
  a:
    model: panda
    base: [0.0, 0.0, 0.0]
    grasp_depth: 0.02       # top grasp: fingertips 2 cm below the top face
  b:
    model: panda
    base: [0.0, 1.2, 0.0]
obstacles:
  table_a: {shape: box, size: [0.5, 0.6, 0.04], pose: [0.5, -0.1, -0.02]}
  table_b: {shape: box, size: [0.5, 0.6, 0.04], pose: [0.5, 1.3, -0.02]}
objects:
  b1: {shape: box, size: [0.05, 0.05, 0.2], pose: [0.45, -0.1, 0.1]}
supports:
  table_a: {body: table_a}
  table_b: {body: table_b}
  goal: {region: [0.4, 1.25, 0.55, 1.4], height: 0.0}
options: {margin: 0.01, steps: 10, substeps: 1}
