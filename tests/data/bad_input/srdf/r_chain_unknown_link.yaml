urdf: package://mbm/assets/robots/panda/panda.urdf
srdf: chain_unknown_link.srdf
