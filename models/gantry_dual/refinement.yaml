# As models/domains/gantry; accept-red and accept-green have no entry: purely symbolic steps.
actions:
  pick: {switch: grasp, robot: "?r", object: "?b", support: "?s", grasp: top}
  place: {switch: release, robot: "?r", object: "?b", support: "?s", placement: region}
fluents:
  "on": "on"
  holding: holding
  handempty: handempty
