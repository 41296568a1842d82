# models/gantry_dual's scene, over the domain in this folder (unit action costs).
domain: .
robots:
  g:
    urdf: ../../../../models/robots/gantry_xz/gantry_xz.urdf
    srdf: ../../../../models/robots/gantry_xz/gantry_xz.srdf   # pairs of links that touch by construction
    gripper: tcp
    fingers: [finger_joint1, finger_joint2]
    hand: [hand, left_finger, right_finger]
    start: [1.0, 0.6, 0.13, 0.13]
obstacles:
  ground: {shape: box, size: [2.6, 0.3, 0.1], pose: [1.0, 0.0, -0.05]}
objects:
  b: {shape: box, size: [0.2, 0.2, 0.2], pose: [0.2, 0.0, 0.1]}
  c: {shape: box, size: [0.2, 0.2, 0.2], pose: [1.0, 0.0, 0.1]}    # in red
supports:
  left: {region: [-0.2, -0.15, 0.6, 0.15], height: 0.0}
  red: {region: [0.85, -0.15, 1.15, 0.15], height: 0.0}
  green: {region: [1.75, -0.15, 2.05, 0.15], height: 0.0}
options: {margin: 0.01, steps: 10, substeps: 1}
