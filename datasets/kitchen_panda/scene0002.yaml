name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
robot_model_name: panda
fixed_frame_transforms:
  []
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
world:
  collision_objects:
    - id: cupboard
      primitives:
        - type: box
          dimensions: [0.721, 1.694, 0.05]
        - type: box
          dimensions: [0.129, 1.694, 0.676]
        - type: box
          dimensions: [0.592, 0.116, 0.676]
        - type: box
          dimensions: [0.592, 0.117, 0.676]
        - type: box
          dimensions: [0.592, 1.461, 0.051]
        - type: box
          dimensions: [0.55, 1.461, 0.062]
      primitive_poses:
        - position: [0.9197822487027566, 0.10221272918961705, 0.6460000000000001]
          orientation: [0, 0, 0, 1]
        - position: [1.2157822487027565, 0.10221272918961705, 1.0090000000000001]
          orientation: [0, 0, 0, 1]
        - position: [0.8552822487027566, -0.6867872708103829, 1.0090000000000001]
          orientation: [0, 0, 0, 1]
        - position: [0.8552822487027566, 0.8907127291896171, 1.0090000000000001]
          orientation: [0, 0, 0, 1]
        - position: [0.8552822487027566, 0.10171272918961705, 1.3215000000000001]
          orientation: [0, 0, 0, 1]
        - position: [0.8762822487027565, 0.10171272918961705, 0.9750000000000001]
          orientation: [0, 0, 0, 1]
    - id: cupboard_door_l
      primitives:
        - type: box
          dimensions: [0.05, 0.846, 0.726]
        - type: cylinder
          dimensions: [0.033, 0.039]
      primitive_poses:
        - position: [0.2653496202636407, 1.2592546825204052, 0.9839]
          orientation: [-0, -0, -0.9294127482027583, 0.3690419264503644]
        - position: [0.041229467024470515, 1.5326915068730347, 0.9848999999999999]
          orientation: [0.657195263778569, 0.2609525279999583, -0.6571928497700056, 0.2609515694695611]
    - id: cupboard_door_r
      primitives:
        - type: box
          dimensions: [0.05, 0.846, 0.726]
        - type: cylinder
          dimensions: [0.032, 0.039]
      primitive_poses:
        - position: [0.20364220490051527, -0.9847318478298749, 0.9839]
          orientation: [0, 0, 0.885449504584515, 0.4647355966902437]
        - position: [-0.0479097321336006, -1.2020976063439155, 0.9848999999999999]
          orientation: [-0.6261084989992787, 0.32861829541798504, 0.6261061991785686, 0.3286170883378021]
    - id: dishwasher_door
      primitives:
        - type: box
          dimensions: [0.049, 0.828, 0.832]
      primitive_poses:
        - position: [0.09278715451015519, -0.32629727081038296, -0.44601736561626465]
          orientation: [0, -0.4780531820344538, 0, 0.8783308916044872]
    - id: kitchen_counter
      primitives:
        - type: box
          dimensions: [0.829, 0.829, 0.071]
        - type: box
          dimensions: [0.241, 0.829, 0.805]
        - type: box
          dimensions: [0.588, 0.829, 0.136]
        - type: box
          dimensions: [0.588, 0.067, 0.669]
        - type: box
          dimensions: [0.588, 0.067, 0.669]
        - type: box
          dimensions: [0.579, 0.695, 0.056]
        - type: box
          dimensions: [0.818, 1.638, 0.677]
        - type: box
          dimensions: [0.213, 1.638, 0.196]
        - type: box
          dimensions: [0.213, 1.638, 0.196]
        - type: box
          dimensions: [0.392, 0.218, 0.196]
        - type: box
          dimensions: [0.392, 0.869, 0.196]
      primitive_poses:
        - position: [0.8687822487027564, -0.326287270810383, -0.6595]
          orientation: [0, 0, 0, 1]
        - position: [1.1627822487027566, -0.326287270810383, -0.22149999999999997]
          orientation: [0, 0, 0, 1]
        - position: [0.7482822487027566, -0.326287270810383, 0.11299999999999999]
          orientation: [0, 0, 0, 1]
        - position: [0.7482822487027566, -0.7072872708103829, -0.2895]
          orientation: [0, 0, 0, 1]
        - position: [0.7482822487027566, 0.05471272918961706, -0.2895]
          orientation: [0, 0, 0, 1]
        - position: [0.7527822487027566, -0.326287270810383, -0.23699999999999993]
          orientation: [0, 0, 0, 1]
        - position: [0.8712822487027566, 0.901212729189617, -0.35649999999999993]
          orientation: [0, 0, 0, 1]
        - position: [0.5687822487027566, 0.901212729189617, 0.08000000000000007]
          orientation: [0, 0, 0, 1]
        - position: [1.1737822487027565, 0.901212729189617, 0.08000000000000007]
          orientation: [0, 0, 0, 1]
        - position: [0.8712822487027566, 0.19121272918961704, 0.08000000000000007]
          orientation: [0, 0, 0, 1]
        - position: [0.8712822487027566, 1.285712729189617, 0.08000000000000007]
          orientation: [0, 0, 0, 1]
