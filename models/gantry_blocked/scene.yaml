# As gantry_tight's world: the goal region is 30 cm long in x (one 20 cm block fits) and block A
# stands in its middle, so A must be taken out (to `left` or `right`) before B goes in.
domain: gantry
robots:
  g:
    urdf: ../robots/gantry_xz/gantry_xz.urdf
    srdf: ../robots/gantry_xz/gantry_xz.srdf   # pairs of links that touch by construction
    gripper: tcp
    fingers: [finger_joint1, finger_joint2]
    hand: [hand, left_finger, right_finger]
    start: [1.0, 0.6, 0.13, 0.13]
obstacles:
  ground: {shape: box, size: [2.6, 0.3, 0.1], pose: [1.0, 0.0, -0.05]}
objects:
  a: {shape: box, size: [0.2, 0.2, 0.2], pose: [1.5, 0.0, 0.1]}   # in the goal region
  b: {shape: box, size: [0.2, 0.2, 0.2], pose: [0.2, 0.0, 0.1]}
supports:
  left: {region: [-0.2, -0.15, 0.6, 0.15], height: 0.0}
  right: {region: [1.85, -0.15, 2.25, 0.15], height: 0.0}
  goal: {region: [1.35, -0.15, 1.65, 0.15], height: 0.0}
options: {margin: 0.01, steps: 10, substeps: 1}
