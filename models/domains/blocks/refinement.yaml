# How each action schema of domain.pddl refines (seed §4): the mode switch at its keyframe.
actions:
  pick: {switch: grasp, robot: "?r", object: "?b", support: "?s", grasp: top}
  place: {switch: release, robot: "?r", object: "?b", support: "?s", placement: region}
  stack: {switch: release, robot: "?r", object: "?b", support: "?c", placement: stack}
# What the predicates mean geometrically, for the certificate s_k ⊆ Φ(q_k); clear has none.
fluents:
  "on": "on"
  holding: holding
  handempty: handempty
symbolic: [clear]     # no geometric meaning, on purpose
