# A scene file whose object names a material that is not defined (tests/cli/CMakeLists.txt).
objects:
  - shape: {sphere: {radius: 1}}
    material: paint
