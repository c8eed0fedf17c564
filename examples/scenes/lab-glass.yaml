# lab-glass: lab-demo with a glass ball in front (the lab's Figure 4).
# The format is docs/scene-format.md.
include: lab-demo.yaml

materials:
  # Clear glass with a faint green tint (as soda-lime glass is), index 1.5; a small mirror term
  # and a sharp highlight, almost no diffuse. With the greenest channel's 0.94, reflectivity
  # 0.06 passes all the light and makes none.
  clear glass: {glass: {ambient: 0, diffuse: 0.02, specular: 0.9, shininess: 300, reflectivity: 0.06, transparency: [0.88, 0.94, 0.9], index_of_refraction: 1.5}}

objects:
  - name: glass ball
    shape: {sphere: {centre: [0.6, -2.2, 0.8], radius: 0.8}}
    material: clear glass
