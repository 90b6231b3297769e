urdf: package://mbm/assets/robots/panda/panda.urdf
srdf: state_unknown_joint.srdf
