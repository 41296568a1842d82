# pick: the tool point goes inside the token (a point grasp); place: the token rests on a pad.
actions:
  pick: {switch: grasp, robot: "?r", object: "?t", support: "?p", grasp: point}
  place: {switch: release, robot: "?r", object: "?t", support: "?p", placement: region}
fluents:
  "on": "on"
  holding: holding
  handempty: handempty
