# PDDLStream's 2D continuous_tamp, rescaled: an x-z gantry over a ground slab (top face z = 0).
# Blocks A and B (20 cm cubes) stand in the region `left`; the goal region is 42 cm long in x,
# so the two blocks fit side by side with 2 cm to spare in all.
domain: gantry
robots:
  g:
    urdf: ../robots/gantry_xz/gantry_xz.urdf
    srdf: ../robots/gantry_xz/gantry_xz.srdf   # pairs of links that touch by construction
    gripper: tcp
    fingers: [finger_joint1, finger_joint2]
    hand: [hand, left_finger, right_finger]
    start: [1.0, 0.6, 0.13, 0.13]          # x, z [m], fingers open
obstacles:
  ground: {shape: box, size: [2.6, 0.3, 0.1], pose: [1.0, 0.0, -0.05]}
objects:
  a: {shape: box, size: [0.2, 0.2, 0.2], pose: [0.0, 0.0, 0.1]}
  b: {shape: box, size: [0.2, 0.2, 0.2], pose: [0.35, 0.0, 0.1]}
supports:
  left: {region: [-0.2, -0.15, 0.6, 0.15], height: 0.0}
  goal: {region: [1.5, -0.15, 1.92, 0.15], height: 0.0}
options: {margin: 0.01, steps: 10, substeps: 1}
