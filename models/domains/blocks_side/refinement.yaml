# As models/domains/blocks, with a side grasp: pick closes the fingers on the box from the side,
# the gripper's approach axis z_g horizontal, at a height the optimiser chooses within `grasps`.
actions:
  pick: {switch: grasp, robot: "?r", object: "?b", support: "?s", grasp: side}
  place: {switch: release, robot: "?r", object: "?b", support: "?s", placement: region}
  stack: {switch: release, robot: "?r", object: "?b", support: "?c", placement: stack}
# What the predicates mean geometrically, for the certificate s_k ⊆ Φ(q_k); clear has none.
fluents:
  "on": "on"
  holding: holding
  handempty: handempty
symbolic: [clear]     # no geometric meaning, on purpose
# Where the side grasp may hold a box: its gripper frame within 80 % of the half height above or
# below the centre (the default, ±50 %, leaves the Panda's wrist within the margin of the table
# under a 7 cm box: its frame must be 5.4 cm up, 1.9 cm above the centre, 54 %).
grasps:
  side: {height: [-0.8, 0.8]}   # fractions of the box's half height about its centre
