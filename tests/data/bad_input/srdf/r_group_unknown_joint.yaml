urdf: package://mbm/assets/robots/panda/panda.urdf
srdf: group_unknown_joint.srdf
