actions:
  pick: {switch: grasp, robot: "?r", object: "?b", support: "?s", grasp: top}
  place: {switch: release, robot: "?r", object: "?b", support: "?s"}
fluents:
  "on": "on"
  holding: holding
  handempty: handempty
symbolic: [sink, stove, cleaned, cooked]
