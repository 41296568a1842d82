# As models/domains/blocks, plus move: free motion (no object changes mode) to where s_k's at
# fluent puts the robot.
actions:
  pick: {switch: grasp, robot: "?r", object: "?b", support: "?s", grasp: top}
  place: {switch: release, robot: "?r", object: "?b", support: "?s", placement: region}
  stack: {switch: release, robot: "?r", object: "?b", support: "?c", placement: stack}
  move: {switch: move, robot: "?r"}
# What the predicates mean geometrically, for the certificate s_k ⊆ Φ(q_k); clear has none.
fluents:
  "on": "on"
  holding: holding
  handempty: handempty
  at: at             # at(r, c): r's joints equal the scene's configuration c (max-norm, below)
symbolic: [clear]
configuration_tolerance: 0.001   # [rad; m for the fingers]
