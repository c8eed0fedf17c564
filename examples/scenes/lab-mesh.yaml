# lab-mesh: lab-full with a glazed vase (a triangle mesh) and a tiled globe on the floor.
# The format is docs/scene-format.md; the models are made by models/make_models.py.
include: lab-full.yaml
camera: {target: [-0.2, 0.1, 0.9], yaw: -1.2, pitch: 0.3, distance: 10.2, vertical_fov: 0.75}
materials:
  # Blue-and-white glaze: the tiles' colours, glossy, with a little mirror.
  glaze:
    image:
      file: models/tiles.png
      base: {phong: {ambient: 0.1, diffuse: 0.9, specular: 0.6, shininess: 80, reflectivity: 0.08}}
  tiled globe:
    image:
      file: models/tiles.png
      scale: [2, 1]
      base: {phong: {ambient: 0.1, diffuse: 0.85, specular: 0.3, shininess: 40}}
objects:
  - mesh:
      file: models/vase.obj
      transform: {translate: [-3.9, 0.2, 0], rotate: {axis: [0, 0, 1], degrees: 200}, scale: 1.35}
    material: glaze
    name: vase
  - name: globe
    shape: {sphere: {centre: [2.6, -1.9, 0.55], radius: 0.55}}
    material: tiled globe
