urdf: package://mbm/assets/robots/panda/panda.urdf
srdf: truncated.srdf
