# As models/domains/pads, with a parallel gripper: pick closes the fingers on the token from the side.
actions:
  pick: {switch: grasp, robot: "?r", object: "?t", support: "?p", grasp: side}
  place: {switch: release, robot: "?r", object: "?t", support: "?p", placement: region}
fluents:
  "on": "on"
  holding: holding
  handempty: handempty
