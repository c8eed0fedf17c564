# csg: CSG solids side by side: the finite cone, a lens (two spheres intersected), a sphere with a bite taken out.
# The format is docs/scene-format.md.
include: lab-room.yaml
camera: {target: [0, 0, 0.9], yaw: -1.45, pitch: 0.3, distance: 8, vertical_fov: 0.7}

materials:
  glazed orange: {phong: {ambient: [0.076, 0.044, 0.012], diffuse: [0.76, 0.44, 0.12], specular: 0.5, shininess: 60, reflectivity: 0.1}}
  glazed green: {phong: {ambient: [0.024, 0.064, 0.04], diffuse: [0.24, 0.64, 0.4], specular: 0.5, shininess: 60, reflectivity: 0.1}}
  glazed blue: {phong: {ambient: [0.032, 0.04, 0.076], diffuse: [0.32, 0.4, 0.76], specular: 0.5, shininess: 60, reflectivity: 0.1}}

objects:
  - name: finite cone
    # The lab's finite cone of height 1, scaled by 1.4, standing on its base with the apex up.
    shape:
      transform:
        translate: [-2.4, 0, 1.4]
        rotate: {axis: [1, 0, 0], degrees: 180}
        scale: 1.4
        shape: {finite_cone: {height: 1}}
    material: glazed orange
  - name: lens
    shape:
      intersection:
        - {sphere: {centre: [-0.7, 0, 1.1], radius: 1.2}}
        - {sphere: {centre: [0.7, 0, 1.1], radius: 1.2}}
    material: glazed green
  - name: bitten sphere
    shape:
      difference:
        - {sphere: {centre: [2.4, 0, 1], radius: 1}}
        - {sphere: {centre: [1.9, -0.7, 1.5], radius: 0.75}}
    material: glazed blue
