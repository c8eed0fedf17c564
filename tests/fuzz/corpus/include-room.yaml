include: room.yaml
camera: {target: [0, 0, 1], distance: 6}
objects:
  - {name: ball, shape: {sphere: {centre: [0, 0, 1], radius: 1}}, material: stone}
