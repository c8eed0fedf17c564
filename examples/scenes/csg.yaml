# csg: CSG solids side by side: the finite cone, a lens (two spheres intersected) and a sphere
# with a bite taken out of it. The twin of the built-in scene `csg` (examples/scenes/lab_scenes.hpp); the format is
# docs/scene-format.md.
camera: {target: [0, 0, 0.9], yaw: -1.45, pitch: 0.3, distance: 8, vertical_fov: 0.7}
background: [0.02, 0.03, 0.06]
ambient_light: [1, 1, 1]
lights:
  - {position: [4, -5, 8], colour: 0.9}

materials:
  stone: {phong: {ambient: [0.09, 0.09, 0.085], diffuse: [0.78, 0.77, 0.74], specular: 0.6, shininess: 90, reflectivity: 0.2}}
  grey vein: {phong: {ambient: [0.05, 0.055, 0.06], diffuse: [0.42, 0.45, 0.5], specular: 0.6, shininess: 90, reflectivity: 0.2}}
  dark vein: {phong: {ambient: [0.015, 0.015, 0.02], diffuse: [0.1, 0.11, 0.14], specular: 0.6, shininess: 90, reflectivity: 0.2}}
  marble:
    marble:
      direction: [1, 0.35, 0]
      frequency: 1.6
      distortion: 3
      noise_scale: 0.45
      gain: 0.5
      seed: 1
      map:
        - {at: 0, material: stone}
        - {at: 0.6, material: stone}
        - {at: 0.85, material: grey vein}
        - {at: 1, material: dark vein}
  glazed orange: {phong: {ambient: [0.076, 0.044, 0.012], diffuse: [0.76, 0.44, 0.12], specular: 0.5, shininess: 60, reflectivity: 0.1}}
  glazed green: {phong: {ambient: [0.024, 0.064, 0.04], diffuse: [0.24, 0.64, 0.4], specular: 0.5, shininess: 60, reflectivity: 0.1}}
  glazed blue: {phong: {ambient: [0.032, 0.04, 0.076], diffuse: [0.32, 0.4, 0.76], specular: 0.5, shininess: 60, reflectivity: 0.1}}

objects:
  - name: marble floor
    shape: {plane: {normal: [0, 0, 1], point: [0, 0, 0]}}
    material: marble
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
