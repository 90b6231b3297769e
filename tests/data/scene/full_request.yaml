# A request using every part of the MotionPlanRequest format mbm reads (test data).
workspace_parameters:
  header:
    frame_id: panda_link0
  min_corner: [-2, -2, -0.5]
  max_corner: [2, 2, 2.5]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2]
    position: [0.25, -0.5]
  attached_collision_objects:
    - link_name: panda_hand
      object:
        id: tool
        meshes:
          - resource: meshes/tetra.obj
            dimensions: [0.1, 0.1, 0.1]
        mesh_poses:
          - position: [0, 0, 0.05]
            orientation: [0, 0, 0, 1]
      touch_links: [panda_hand]
goal_constraints:
  - name: pose goal
    joint_constraints:
      - joint_name: panda_joint1
        position: 0.5
        tolerance_above: 0.01
        tolerance_below: 0.02
        weight: 0.5
      - joint_name: panda_joint2
        position: -1.25
    position_constraints:
      - header:
          frame_id: panda_link0
        link_name: panda_hand
        target_point_offset: {x: 0, y: 0, z: 0.1}
        constraint_region:
          primitives:
            - type: box
              dimensions: [0.02, 0.02, 0.02]
            - type: sphere
              dimensions: [0.01]
          primitive_poses:
            - position: [0.5, 0, 0.4]
              orientation: [0, 0, 0, 1]
            - position: [0.5, 0.1, 0.4]
              orientation: [0, 0, 0, 1]
          meshes:
            - vertices: [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]]
              triangles: [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
          mesh_poses:
            - position: [0.4, 0, 0.4]
              orientation: [0, 0, 0, 1]
        weight: 1
    orientation_constraints:
      - header:
          frame_id: panda_link0
        link_name: panda_hand
        orientation: [1, 0, 0, 0]
        absolute_x_axis_tolerance: 0.1
        absolute_y_axis_tolerance: 0.1
        absolute_z_axis_tolerance: 3.14159
        parameterization: 1
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.5
path_constraints:
  name: keep level
  orientation_constraints:
    - link_name: panda_hand
      orientation: {x: 0.7071067811865476, y: 0.7071067811865476, z: 0, w: 0}
      absolute_x_axis_tolerance: 0.2
      absolute_y_axis_tolerance: 0.2
      absolute_z_axis_tolerance: 6.3
      weight: 0.75
pipeline_id: ompl
planner_id: RRTConnectkConfigDefault
group_name: panda_arm
num_planning_attempts: 4
allowed_planning_time: 12.5
max_velocity_scaling_factor: 0.5
max_acceleration_scaling_factor: 0.25
