# A scene whose mesh file does not exist (test data: loading must fail naming it).
world:
  collision_objects:
    - id: ghost
      meshes:
        - resource: meshes/does_not_exist.stl
      mesh_poses:
        - position: [0, 0, 0]
          orientation: [0, 0, 0, 1]
