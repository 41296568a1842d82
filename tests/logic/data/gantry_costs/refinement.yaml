# pick closes the fingers on a block from above; place sets it down inside a region.
actions:
  pick: {switch: grasp, robot: "?r", object: "?b", support: "?s", grasp: top}
  place: {switch: release, robot: "?r", object: "?b", support: "?s", placement: region}
fluents:
  "on": "on"
  holding: holding
  handempty: handempty
