# How each action schema of domain.pddl refines (seed §4): the mode switch at its keyframe.
# handover: ?from keeps its grasp and ?to grasps too at the keyframe; afterwards ?to alone holds.
actions:
  pick: {switch: grasp, robot: "?r", object: "?b", support: "?s", grasp: top}
  place: {switch: release, robot: "?r", object: "?b", support: "?s", placement: region}
  handover: {switch: handover, robot: "?from", to: "?to", object: "?b", grasp: side}
# What the predicates mean geometrically, for the certificate s_k ⊆ Φ(q_k).
fluents:
  "on": "on"
  holding: holding
  handempty: handempty
