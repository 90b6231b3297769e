# A scene using every part of the PlanningScene format mbm reads (test data).
name: full test scene
robot_model_name: panda
is_diff: false
robot_state:
  joint_state:
    header:
      frame_id: panda_link0
    name: [panda_joint1, panda_joint2, panda_finger_joint1]
    position: [0.1, -0.785, 0.035]
    velocity: [0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0.5, -0.25, 0], rotation: [0, 0, 0.3826834323650898, 0.9238795325112867]}]
    twist: []
    wrench: []
  attached_collision_objects:
    - link_name: panda_hand
      object:
        header:
          frame_id: panda_hand
        id: held_can
        primitives:
          - type: cylinder
            dimensions: [0.12, 0.03]
        primitive_poses:
          - position: [0, 0, 0.1]
            orientation: [0, 0, 0, 1]
      touch_links: [panda_leftfinger, panda_rightfinger]
      weight: 0.25
  is_diff: true
fixed_frame_transforms:
  - header:
      frame_id: world
    child_frame_id: panda_link0
    transform:
      translation: [0.1, 0.2, 0.3]
      rotation: {x: 0, y: 0, z: 0.7071067811865476, w: 0.7071067811865476}
allowed_collision_matrix:
  entry_names: [panda_hand, panda_link0, table]
  entry_values:
    - [false, false, true]
    - [false, false, true]
    - [true, true, false]
  default_entry_names: [held_can, shelf]
  default_entry_values: [true, false]
world:
  collision_objects:
    - header:
        frame_id: world
      id: all_primitives
      pose:
        position: [1, 0, 0.5]
        orientation: [0, 0, 0.2588190451025207, 0.9659258262890683]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
        - type: sphere
          dimensions: [0.05]
        - type: CYLINDER
          dimensions: [0.2, 0.01]
        - type: cone
          dimensions: [0.3, 0.1]
      primitive_poses:
        - position: [0.8, 0, 0.44]
          orientation: [0, 0, 0, 1]
        - position: [0.1, 0.2, 0.3]
          orientation: [0.1, 0.2, 0.3, 0.4]
        - position: {x: -0.5, y: 1e-3, z: 2.5}
          orientation: [0, 0.383, 0, 0.924]
        - {}
      operation: add
    - id: inline_mesh
      meshes:
        - vertices: [[0, 0, 0], [1, 0, 0], {x: 0, y: 1, z: 0}, [0, 0, 1]]
          triangles: [[0, 2, 1], [0, 1, 3], {vertex_indices: [0, 3, 2]}, [1, 2, 3]]
      mesh_poses:
        - position: [0.3, 0.3, 0]
          orientation: [0, 0, 0, 1]
    - header:
        frame_id: panda_link0
      id: file_mesh
      meshes:
        - resource: meshes/tetra.obj
          dimensions: [0.5, 0.25, 2]
        - resource: meshes/tetra.obj
      mesh_poses:
        - position: [-0.3, 0.3, 0]
          orientation: [-0.5, 0.5, -0.5, 0.5]
        - position: [-0.3, -0.3, 0]
          orientation: [0, 0, 0, 1]
    - id: floor
      planes:
        - coef: [0, 0, 1, 0.02]
      plane_poses:
        - position: [0, 0, 0]
          orientation: [0, 0, 0, 1]
