# lab-cone: the finite cone (an infinite cone cut by a half-space) on the marble floor.
# The format is docs/scene-format.md.
include: lab-room.yaml
camera: {target: [0, 0, 0.8], yaw: -1.2, pitch: 0.35, distance: 6, vertical_fov: 0.75}

materials:
  glazed orange: {phong: {ambient: [0.076, 0.044, 0.012], diffuse: [0.76, 0.44, 0.12], specular: 0.5, shininess: 60, reflectivity: 0.15}}

objects:
  - name: finite cone
    # The lab's finite cone of height 1, scaled by 1.6, standing on its base with the apex up.
    shape:
      transform:
        translate: [0, 0, 1.6]
        rotate: {axis: [1, 0, 0], degrees: 180}
        scale: 1.6
        shape: {finite_cone: {height: 1}}
    material: glazed orange
