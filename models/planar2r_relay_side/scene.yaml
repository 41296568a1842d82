# planar2r_relay with a parallel gripper (planar2r_gripper.urdf) and a side grasp: the fingers
# close across the token (a cylinder, 4 cm wide) at half its height. The world is planar2r_relay's:
# three raised pads 0.54-0.55 m from the shoulder axis (pad_a right, pad_b front, pad_c left), a
# low post between the shoulder and pad_b; the token starts on pad_a and must end on pad_c.
# A round token may be gripped from any horizontal direction; the arm's two joints fix the
# gripper's heading once its frame is on the token's axis.
robots:
  arm:
    urdf: ../robots/planar2r/planar2r_gripper.urdf
    srdf: ../robots/planar2r/planar2r_gripper.srdf   # pairs of links that touch by construction
    gripper: tcp
    fingers: [finger_joint1, finger_joint2]
    hand: [palm, left_finger, right_finger]
    start: [-1.5, 2.4, 0.04, 0.04]        # j1, j2 [rad], fingers open [m]
obstacles:
  table: {shape: box, size: [1.2, 1.4, 0.04], pose: [0.3, 0.0, -0.02]}
  pad_a: {shape: box, size: [0.12, 0.12, 0.03], pose: [0.3, -0.45, 0.015]}
  pad_b: {shape: box, size: [0.12, 0.12, 0.03], pose: [0.55, 0.0, 0.015]}
  pad_c: {shape: box, size: [0.12, 0.12, 0.03], pose: [0.3, 0.45, 0.015]}
  post: {shape: box, size: [0.06, 0.06, 0.15], pose: [0.35, 0.0, 0.075]}
objects:
  token: {shape: cylinder, size: [0.02, 0.08], pose: [0.3, -0.45, 0.07]}
supports:
  pad_a: {body: pad_a}
  pad_b: {body: pad_b}
  pad_c: {body: pad_c}
options: {margin: 0.01, steps: 10, substeps: 1}
