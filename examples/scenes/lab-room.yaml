# lab-room: the room every lab scene stands in: the glossy marble floor, one light, a night-blue background.
# Each lab scene includes it; the format is docs/scene-format.md.
background: [0.02, 0.03, 0.06]
ambient_light: [1, 1, 1]
lights:
  - {position: [4, -5, 8], colour: 0.9}

materials:
  # White stone with grey-blue veins, lightly reflective.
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

objects:
  - name: marble floor
    shape: {plane: {normal: [0, 0, 1], point: [0, 0, 0]}}
    material: marble
