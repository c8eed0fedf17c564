# lab-full: lab-demo with the finite cone and the glass ball.
# The format is docs/scene-format.md.
include: lab-glass.yaml

materials:
  glazed orange: {phong: {ambient: [0.076, 0.044, 0.012], diffuse: [0.76, 0.44, 0.12], specular: 0.5, shininess: 60, reflectivity: 0.15}}

objects:
  - name: finite cone
    # The lab's finite cone of height 1, standing on its base with the apex up.
    shape:
      transform:
        translate: [-2.2, -2.0, 1]
        rotate: {axis: [1, 0, 0], degrees: 180}
        shape: {finite_cone: {height: 1}}
    material: glazed orange
