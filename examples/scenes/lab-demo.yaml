# lab-demo: two mirror balls bouncing on a glossy marble floor, a wood ball, one light.
# The format is docs/scene-format.md.
include: lab-room.yaml
camera: {target: [0, 0.6, 1], yaw: -1.2, pitch: 0.3, distance: 9, vertical_fov: 0.75}

materials:
  red mirror: {phong: {ambient: [0.045, 0.0125, 0.01], diffuse: [0.225, 0.0625, 0.05], specular: 0.8, shininess: 120, reflectivity: 0.6}}
  blue mirror: {phong: {ambient: [0.01, 0.02, 0.045], diffuse: [0.05, 0.1, 0.225], specular: 0.8, shininess: 120, reflectivity: 0.6}}
  # Dark early wood and light late wood, both mostly diffuse as unvarnished wood is; the light
  # wood is a little glossier (denser, smoother cell walls).
  wood:
    wood:
      dark: {phong: {ambient: [0.035, 0.018, 0.008], diffuse: [0.33, 0.16, 0.06], specular: 0.08, shininess: 10}}
      light: {phong: {ambient: [0.08, 0.055, 0.03], diffuse: [0.82, 0.58, 0.33], specular: 0.22, shininess: 30}}
      ring_constant: 10
      ring_exponent: 0.8
      year_jitter: 0.25
      grain_amplitude: 0.02
      grain_frequency: 3
      seed: 7

objects:
  - name: red ball
    shape: {sphere: {centre: [-1.4, 0, 1], radius: 1}}
    material: red mirror
    motion: {bounce: {period: 1.2, height: 1.5, phase: 0}}
  - name: blue ball
    shape: {sphere: {centre: [1.4, 0.4, 1], radius: 1}}
    material: blue mirror
    motion: {bounce: {period: 1.2, height: 1.5, phase: 0.5}}
  - name: wood ball
    # The growth axis is tilted so that the rings show.
    shape:
      transform:
        translate: [3.4, 2.4, 0.9]
        rotate: {axis: [1, 0.3, 0], radians: 1.1}
        shape: {sphere: {radius: 0.9}}
    material: wood
