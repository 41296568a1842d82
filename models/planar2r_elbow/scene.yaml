# A planar 2R arm picks a token from the pad in front of it, where a tall pillar stands at the
# place its elbow would take on its start's side (elbow to the right), and puts it on the pad
# at its left. It starts pointing at the front pad, folded with its elbow to the right; it must
# reach the pad with its elbow to the left.
domain: pads
robots:
  arm:
    urdf: ../robots/planar2r/planar2r.urdf
    gripper: tip
    start: [0.0, 2.4]
obstacles:
  table: {shape: box, size: [1.2, 1.4, 0.04], pose: [0.3, 0.0, -0.02]}
  pad_b: {shape: box, size: [0.12, 0.12, 0.03], pose: [0.55, 0.0, 0.015]}
  pad_c: {shape: box, size: [0.12, 0.12, 0.03], pose: [0.3, 0.45, 0.015]}
  pillar: {shape: cylinder, size: [0.04, 0.5], pose: [0.309, -0.254, 0.25]}
objects:
  token: {shape: cylinder, size: [0.03, 0.08], pose: [0.55, 0.0, 0.07]}
supports:
  pad_b: {body: pad_b}
  pad_c: {body: pad_c}
options: {margin: 0.01, steps: 10, substeps: 1}
