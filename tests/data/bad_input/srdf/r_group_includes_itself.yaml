urdf: package://mbm/assets/robots/panda/panda.urdf
srdf: group_includes_itself.srdf
