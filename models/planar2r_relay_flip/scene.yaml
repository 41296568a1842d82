# A planar 2R arm (shoulder 0.2 m above the table, links 0.4 and 0.35 m, tool point 7 cm above
# the table) and three raised pads 0.54-0.55 m from the shoulder axis: pad_a at the right
# (y < 0), pad_b in front, pad_c at the left. A low post (15 cm, under the links) stands between
# the shoulder and pad_b, so the token cannot go straight between pad_a and pad_c.
# The opposite start of planar2r_relay: the arm starts folded at the right as there, but the
# token starts on pad_c, at the left, and must end on pad_a.
domain: pads
robots:
  arm:
    urdf: ../robots/planar2r/planar2r.urdf
    gripper: tip
    start: [-1.5, 2.4]                    # j1, j2 [rad]
obstacles:
  table: {shape: box, size: [1.2, 1.4, 0.04], pose: [0.3, 0.0, -0.02]}
  pad_a: {shape: box, size: [0.12, 0.12, 0.03], pose: [0.3, -0.45, 0.015]}
  pad_b: {shape: box, size: [0.12, 0.12, 0.03], pose: [0.55, 0.0, 0.015]}
  pad_c: {shape: box, size: [0.12, 0.12, 0.03], pose: [0.3, 0.45, 0.015]}
  post: {shape: box, size: [0.06, 0.06, 0.15], pose: [0.35, 0.0, 0.075]}
objects:
  token: {shape: cylinder, size: [0.03, 0.08], pose: [0.3, 0.45, 0.07]}
supports:
  pad_a: {body: pad_a}
  pad_b: {body: pad_b}
  pad_c: {body: pad_c}
options: {margin: 0.01, steps: 10, substeps: 1}
